// Waiting for a writer's readers: the tools publish nothing before the
// readers they publish for have matched (a plot before its reader is lost).
#pragma once

#include <chrono>
#include <thread>

#include "radbias/idl/bus.h"

namespace radbias::tools {

// Waits until `writer` has matched at least `readers` readers. False at the
// deadline, or as soon as give_up() is true (interrupted, the peer died).
template <typename GiveUp>
bool wait_for_matched_readers(eprosima::fastdds::dds::DataWriter* writer, int readers,
                              std::chrono::steady_clock::time_point deadline, GiveUp&& give_up) {
  while (bus::matched_readers(writer) < readers) {
    if (give_up() || std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace radbias::tools
