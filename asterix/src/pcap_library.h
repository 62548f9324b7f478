// Internal to radbias_asterix: libpcap loaded on first use (dlopen) instead
// of at the start of every program linked with the library. With the
// libraries it pulls in (D-Bus, systemd, gcrypt, lz4, zstd, ...) it cost
// CPU at each start: `radbias --version` took 8.8 ms with it, 4.4 ms without
// (docs/performance.md). The functions used, under
// their libpcap names and with their libpcap contract; when libpcap cannot
// be loaded the two that open a handle fail as libpcap does (a null handle,
// the reason in errbuf where there is one) and the others are never reached.
#pragma once

#include <pcap/pcap.h>

#include <cstdio>

namespace radbias::asterix::libpcap {

pcap_t* pcap_open_offline_with_tstamp_precision(const char* path, u_int precision, char* errbuf);
pcap_t* pcap_open_dead_with_tstamp_precision(int link_type, int snap_length, u_int precision);
void pcap_close(pcap_t* pcap);
int pcap_datalink(pcap_t* pcap);
const char* pcap_datalink_val_to_name(int link_type);
int pcap_next_ex(pcap_t* pcap, pcap_pkthdr** header, const u_char** data);
char* pcap_geterr(pcap_t* pcap);
std::FILE* pcap_file(pcap_t* pcap);
pcap_dumper_t* pcap_dump_open(pcap_t* pcap, const char* path);
void pcap_dump(u_char* dumper, const pcap_pkthdr* header, const u_char* data);
int pcap_dump_flush(pcap_dumper_t* dumper);
void pcap_dump_close(pcap_dumper_t* dumper);

}  // namespace radbias::asterix::libpcap
