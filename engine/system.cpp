#include "system.hpp"

#include <cmath>
#include <sstream>

namespace gd {

System::System(Particles grains, std::optional<Intruder> intruder, const SystemParams& params, Start start)
    : p_(std::move(grains)), intruder_(intruder), params_(params), nl_(params.skin) {
  setup_.law = params.law;
  setup_.dt = params.dt;
  setup_.box = params.box;
  if (start == Start::Evaluate) {
    refresh();
  } else {
    nl_.build(p_, this->intruder());
    rebuild_requested_ = true;  // as the run that wrote the checkpoint did at this step
  }
}

void System::refresh() {
  nl_.build(p_, intruder());
  evaluate_forces();
}

void System::evaluate_forces() { forces_reference(setup_, p_, nl_, intruder(), result_); }

void System::check_overlap() const {
  if (result_.worst_overlap <= params_.max_overlap) return;
  std::ostringstream m;
  m << "blow-up at step " << steps_ << " (t = " << time_ << " s): grain " << p_.id[result_.worst_slot]
    << " overlaps by " << result_.worst_overlap << " of the sum of radii (limit " << params_.max_overlap
    << "); use a smaller time.dt (now " << params_.dt << " s)";
  throw BlowUp(m.str(), steps_, p_.id[result_.worst_slot]);
}

void System::step() {
  const double dt = params_.dt;
  half_kick(p_, dt, params_.g);
  drift(p_, dt);
  if (intruder_) {
    intruder_->x += dt * intruder_->vx;
    intruder_->y += dt * intruder_->vy;
  }
  time_ += dt;
  ++steps_;

  const Motion m = nl_.motion(p_, intruder());
  if (!std::isfinite(m.sum_d2)) {
    std::size_t bad = 0;
    while (bad < p_.size() && std::isfinite(p_.x[bad]) && std::isfinite(p_.y[bad])) ++bad;
    const std::uint32_t id = bad < p_.size() ? p_.id[bad] : 0;
    std::ostringstream msg;
    msg << "blow-up at step " << steps_ << " (t = " << time_ << " s): grain " << id
        << " has a non-finite position; use a smaller time.dt (now " << dt << " s)";
    throw BlowUp(msg.str(), steps_, id);
  }
  if (rebuild_requested_ || nl_.stale(m)) {
    nl_.build(p_, intruder());
    rebuild_requested_ = false;
  }
  evaluate_forces();
  check_overlap();
  half_kick(p_, dt, params_.g);
}

}  // namespace gd
