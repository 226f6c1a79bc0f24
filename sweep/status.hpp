#pragma once
// graindrag status DIR: where a sweep stands, from its directory alone (it may be running meanwhile, in
// this process or others): replicas done / running / checkpointed / pending / failed, the failures with
// their messages, the throughput so far and an ETA.
#include <string>

#include "sweep/layout.hpp"

namespace gd::sweep {

std::string status_report(const Layout& layout);

}  // namespace gd::sweep
