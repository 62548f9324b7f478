/* A subscriber of another DDS vendor, Cyclone DDS (Debian's cyclonedds-dev),
 * built from radbias's own IDL by Cyclone's idlc: it reads radbias/biases and
 * radbias/status as any vendor's subscriber in a fusion centre would, and
 * prints one JSON line per sample received. With --exclusive it asks for
 * EXCLUSIVE ownership, as a hot-standby pair's subscribers must
 * (deploy/standby/README.md). Each estimate names the service whose
 * participant wrote it (the estimator_id of that participant's
 * radbias/status), as radbias-echo does. The interop tests
 * (tests/service/interop_test.cpp) run it; the network it uses is the
 * CYCLONEDDS_URI of its environment.
 *
 *   radbias_cyclone_subscriber DOMAIN SECONDS [--exclusive]
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "radbias_types.h"

#define MAX_SOURCES 16

struct source {
  dds_guid_t participant;
  char estimator_id[65];
};

static struct source sources[MAX_SOURCES];
static int source_count = 0;

static int64_t wall_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

/* The participant of the writer of a sample, from the reader's matches. */
static int participant_of(dds_entity_t reader, dds_instance_handle_t publication,
                          dds_guid_t* participant) {
  dds_builtintopic_endpoint_t* writer = dds_get_matched_publication_data(reader, publication);
  if (writer == NULL) return 0;
  *participant = writer->participant_key;
  dds_builtintopic_free_endpoint(writer);
  return 1;
}

static const char* estimator_of(const dds_guid_t* participant) {
  for (int i = 0; i < source_count; ++i) {
    if (memcmp(sources[i].participant.v, participant->v, sizeof participant->v) == 0) {
      return sources[i].estimator_id;
    }
  }
  return NULL;
}

static void remember(const dds_guid_t* participant, const char* estimator_id) {
  for (int i = 0; i < source_count; ++i) {
    if (memcmp(sources[i].participant.v, participant->v, sizeof participant->v) == 0) return;
  }
  if (source_count == MAX_SOURCES) return;
  sources[source_count].participant = *participant;
  snprintf(sources[source_count].estimator_id, sizeof sources[source_count].estimator_id, "%s",
           estimator_id);
  ++source_count;
}

/* JSON has no infinity: null for no information. */
static void print_number(const char* key, double value) {
  if (isfinite(value)) {
    printf(",\"%s\":%.17g", key, value);
  } else {
    printf(",\"%s\":null", key);
  }
}

static const char* status_name(radbias_EstimateStatus status) {
  switch (status) {
    case radbias_CONVERGING:
      return "CONVERGING";
    case radbias_VALID:
      return "VALID";
    case radbias_UNOBSERVABLE:
      return "UNOBSERVABLE";
    case radbias_STALE:
      return "STALE";
  }
  return "?";
}

static dds_qos_t* reader_qos(int exclusive) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  if (exclusive) {
    dds_qset_ownership(qos, DDS_OWNERSHIP_EXCLUSIVE);
    /* A lease at least the writers' 1 s: it matches their MANUAL_BY_TOPIC. */
    dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
  }
  return qos;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s DOMAIN SECONDS [--exclusive]\n", argv[0]);
    return 1;
  }
  const int domain = atoi(argv[1]);
  const double seconds = atof(argv[2]);
  const int exclusive = argc > 3 && strcmp(argv[3], "--exclusive") == 0;

  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone: cannot create a participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t bias_topic =
      dds_create_topic(participant, &radbias_BiasEstimate_desc, "radbias/biases", NULL, NULL);
  const dds_entity_t status_topic =
      dds_create_topic(participant, &radbias_EstimatorStatus_desc, "radbias/status", NULL, NULL);
  dds_qos_t* bias_qos = reader_qos(exclusive);
  dds_qos_t* status_qos = reader_qos(0);
  const dds_entity_t biases = dds_create_reader(participant, bias_topic, bias_qos, NULL);
  const dds_entity_t statuses = dds_create_reader(participant, status_topic, status_qos, NULL);
  dds_delete_qos(bias_qos);
  dds_delete_qos(status_qos);
  if (bias_topic < 0 || status_topic < 0 || biases < 0 || statuses < 0) {
    fprintf(stderr, "cyclone: cannot create the topics and readers\n");
    return 1;
  }
  fprintf(stderr, "cyclone: listening on domain %d%s\n", domain, exclusive ? " (exclusive)" : "");

  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  const int64_t end = wall_ns() + (int64_t)(seconds * 1e9);
  while (wall_ns() < end) {
    samples[0] = NULL;
    while (dds_take(statuses, samples, info, 1, 1) > 0) {
      const radbias_EstimatorStatus* s = samples[0];
      if (info[0].valid_data) {
        dds_guid_t from;
        if (participant_of(statuses, info[0].publication_handle, &from)) {
          remember(&from, s->estimator_id);
        }
        printf("{\"topic\":\"radbias/status\",\"estimator_id\":\"%s\",\"plots_received\":%" PRIu64
               ",\"plots_rejected\":%" PRIu64 ",\"feed_silent\":%s,\"received_ns\":%" PRId64 "}\n",
               s->estimator_id, s->plots_received, s->plots_rejected,
               s->feed_silent ? "true" : "false", wall_ns());
      }
      dds_return_loan(statuses, samples, 1);
      samples[0] = NULL;
    }
    while (dds_take(biases, samples, info, 1, 1) > 0) {
      const radbias_BiasEstimate* e = samples[0];
      if (info[0].valid_data) {
        dds_guid_t from;
        const char* source =
            participant_of(biases, info[0].publication_handle, &from) ? estimator_of(&from) : NULL;
        printf(
            "{\"topic\":\"radbias/biases\",\"radar_id\":%u,\"status\":\"%s\",\"time_ns\":%" PRId64,
            e->radar_id, status_name(e->status), e->time_ns);
        print_number("range_offset_m", e->range_offset_m);
        print_number("range_gain", e->range_gain);
        print_number("azimuth_offset_rad", e->azimuth_offset_rad);
        print_number("std_range_offset_m", e->std_range_offset_m);
        printf(",\"observations_used\":%u", e->observations_used);
        if (source != NULL) {
          printf(",\"source\":\"%s\"", source);
        } else {
          printf(",\"source\":null");
        }
        printf(",\"received_ns\":%" PRId64 "}\n", wall_ns());
      }
      dds_return_loan(biases, samples, 1);
      samples[0] = NULL;
    }
    fflush(stdout);
    dds_sleepfor(DDS_MSECS(20));
  }
  dds_delete(participant);
  return 0;
}
