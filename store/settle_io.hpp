#pragma once
// The settling report as attributes of a group (/settle in bed and replica files).
#include "io/h5.hpp"
#include "replica/replica.hpp"

namespace gd::store {

void write_settle(const io::h5::Group& g, const replica::SettleReport& s);
replica::SettleReport read_settle(const io::h5::Group& g);

}  // namespace gd::store
