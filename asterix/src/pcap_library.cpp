#include "pcap_library.h"

#include <dlfcn.h>

#include <cstring>
#include <string>
#include <type_traits>

namespace radbias::asterix::libpcap {
namespace {

// libpcap's entry points, looked up once.
struct Library {
  std::string error;  // why it could not be loaded; empty when loaded
  decltype(&::pcap_open_offline_with_tstamp_precision) open_offline = nullptr;
  decltype(&::pcap_open_dead_with_tstamp_precision) open_dead = nullptr;
  decltype(&::pcap_close) close = nullptr;
  decltype(&::pcap_datalink) datalink = nullptr;
  decltype(&::pcap_datalink_val_to_name) datalink_val_to_name = nullptr;
  decltype(&::pcap_next_ex) next_ex = nullptr;
  decltype(&::pcap_geterr) geterr = nullptr;
  decltype(&::pcap_file) file = nullptr;
  decltype(&::pcap_dump_open) dump_open = nullptr;
  decltype(&::pcap_dump) dump = nullptr;
  decltype(&::pcap_dump_flush) dump_flush = nullptr;
  decltype(&::pcap_dump_close) dump_close = nullptr;
};

Library load() {
  Library library;
  void* handle = nullptr;
  // Debian's name of the runtime library first, then upstream's.
  for (const char* name : {"libpcap.so.0.8", "libpcap.so.1", "libpcap.so"}) {
    handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (handle != nullptr) break;
  }
  if (handle == nullptr) {
    const char* reason = dlerror();
    library.error = std::string("cannot load libpcap: ") + (reason != nullptr ? reason : "");
    return library;
  }
  bool found = true;
  auto find = [&](auto* function, const char* symbol) {
    *function = reinterpret_cast<std::remove_pointer_t<decltype(function)>>(dlsym(handle, symbol));
    found = found && *function != nullptr;
  };
  find(&library.open_offline, "pcap_open_offline_with_tstamp_precision");
  find(&library.open_dead, "pcap_open_dead_with_tstamp_precision");
  find(&library.close, "pcap_close");
  find(&library.datalink, "pcap_datalink");
  find(&library.datalink_val_to_name, "pcap_datalink_val_to_name");
  find(&library.next_ex, "pcap_next_ex");
  find(&library.geterr, "pcap_geterr");
  find(&library.file, "pcap_file");
  find(&library.dump_open, "pcap_dump_open");
  find(&library.dump, "pcap_dump");
  find(&library.dump_flush, "pcap_dump_flush");
  find(&library.dump_close, "pcap_dump_close");
  if (!found) library.error = "cannot load libpcap: a function is missing";
  return library;
}

const Library& library() {
  static const Library loaded = load();
  return loaded;
}

}  // namespace

pcap_t* pcap_open_offline_with_tstamp_precision(const char* path, u_int precision, char* errbuf) {
  const Library& l = library();
  if (!l.error.empty()) {
    std::snprintf(errbuf, PCAP_ERRBUF_SIZE, "%s", l.error.c_str());
    return nullptr;
  }
  return l.open_offline(path, precision, errbuf);
}

pcap_t* pcap_open_dead_with_tstamp_precision(int link_type, int snap_length, u_int precision) {
  const Library& l = library();
  return l.error.empty() ? l.open_dead(link_type, snap_length, precision) : nullptr;
}

void pcap_close(pcap_t* pcap) { library().close(pcap); }
int pcap_datalink(pcap_t* pcap) { return library().datalink(pcap); }
const char* pcap_datalink_val_to_name(int link_type) {
  return library().datalink_val_to_name(link_type);
}
int pcap_next_ex(pcap_t* pcap, pcap_pkthdr** header, const u_char** data) {
  return library().next_ex(pcap, header, data);
}
char* pcap_geterr(pcap_t* pcap) { return library().geterr(pcap); }
std::FILE* pcap_file(pcap_t* pcap) { return library().file(pcap); }
pcap_dumper_t* pcap_dump_open(pcap_t* pcap, const char* path) {
  return library().dump_open(pcap, path);
}
void pcap_dump(u_char* dumper, const pcap_pkthdr* header, const u_char* data) {
  library().dump(dumper, header, data);
}
int pcap_dump_flush(pcap_dumper_t* dumper) { return library().dump_flush(dumper); }
void pcap_dump_close(pcap_dumper_t* dumper) { library().dump_close(dumper); }

}  // namespace radbias::asterix::libpcap
