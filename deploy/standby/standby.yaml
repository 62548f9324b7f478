# The standby of a hot-standby pair of radbias-service (deploy/standby/README.md;
# schema: service/README.md). The primary runs the same file on another host
# with its own estimator_id and a higher ownership_strength.
# Relative paths are relative to this file's directory.
estimator_id: radbias-standby   # key of its radbias/status samples: one per instance
domain_id: 0
# qos_file: absent, the nearest share/radbias/radbias-qos.xml above the executable
participant_profile: radbias_participant   # or radbias_participant_loopback: one machine only
log_level: info
# Discovery through Fast DDS discovery servers instead of multicast
# (deploy/discovery/README.md): ADDRESS:PORT, the Nth the server of id N.
# discovery_servers: [10.0.0.1:11811]
# Exclusive ownership of the bias topics: subscribers that ask for it take the
# strongest live instance's corrections (standby: 10), at strength 0 until
# this instance's estimate is VALID (deploy/standby/README.md).
ownership_strength: 10
# DDS Security (deploy/security/README.md): the output of make-credentials.sh
# and the identity of this service in it; every participant of the domain
# must then be secured too.
# security:
#   dir: /etc/radbias/security
#   identity: service

sites:
  learn_from_dds: true         # radars not configured below come from radbias/sites
  # file: /etc/radbias/sites.yaml   # a sites file (interfaces.md section 2)
  # radars: []                      # or radars inline, in the sites-file format

estimator:
  method: ml                   # maximum likelihood on the window's plots (or wls)
  segment_s: 300               # ml: a target's plots form one segment per 300 s
  deg_kind: scaled             # Deg on D^-1/2 A D^-1/2 (method.md section 4)
  min_deg: 1.0e-3              # below it, enough observations are UNOBSERVABLE
  min_observations: 300        # per radar, before an estimate can be VALID
  require_cluster_covariance: true   # VALID only with the honest (jackknife) covariance
  solve_period_s: 10           # re-estimate every 10 s of measurement time ...
  solve_every_observations: 2000     # ... and every 2000 new observations
  stale_after_s: 30            # a radar silent this long (measurement time) is STALE
  reorder_window_s: 2          # feeds may be this much out of time order
  window_s: 3600               # estimate on the last hour of plots (no cap: ~100 MB at 24 radars)
  time_backwards_tolerance_s: 2   # a radar's plot this much older than its newest: rejected
  duplicate_memory: 4096       # per radar, recent plots remembered for the duplicate check
  pending_site_s: 60           # wall clock: plots that come before their radar's site wait for it ...
  pending_site_plots: 20000    # ... and at most this many of them in all
  plausibility:                # no estimate of any status is published beyond these
    range_offset_m: 10000
    range_gain: 0.02
    azimuth_offset_rad: 0.1
    elevation_offset_rad: 0.05
    time_offset_s: 10
  prune: false                 # wls only: the paper's greedy pruning pass before each solve
  estimate_elevation: false
  cluster_bucket_s: 120        # clusters of the jackknife: one target over 120 s

feed_silence_s: 30             # wall clock: no plot at all this long -> every radar STALE
radar_silence_s: 10            # wall clock: one radar without plots this long, or whose writer left the bus -> STALE
status_period_s: 1             # wall clock, between radbias/status samples
max_queued_samples: 1000000
max_future_s: 10               # a plot stamped this far after the wall clock: rejected ("future")
log_interval_s: 10             # at most one warning per radar and rejection reason this often

persistence:                   # restart without loss (service/README.md)
  file: /var/lib/radbias/radbias-standby.snapshot   # empty or absent: no snapshots
  period_s: 10                 # wall clock, between snapshots (and one at shutdown)
