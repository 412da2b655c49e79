// despin-twin in a closed loop (docs/resync.md, docs/faults.md): the plant's measurements, the
// lockstep delivery gate and the journal a restarted twin replays.
#include <iostream>

#include "twin_service.hpp"
#include "wire/measurement_wire.hpp"
#include "wire/sample_checks.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

void TwinService::take_measurements() {
  if (!measurements_in_) return;
  std::vector<mission::RotationMeasurement> batch;
  // Forget what is older than the estimator accepts (a repeat of it is too old to apply).
  const double forget_before_s = current().t_s - 2.0 * estimator_->config().history_s - 1.0;
  while (!seen_.empty() && std::get<0>(*seen_.begin()) < forget_before_s) seen_.erase(seen_.begin());
  for (const auto& m : measurements_in_->take_all()) {
    if (const Rejection why = check_measurement(m, shell_.target_id())) {
      counters_.rejected.add(*why, "RotationMeasurement", m.seq(), "from " + m.source());
      continue;
    }
    ++counters_.samples_in;
    if (is_delivery_marker(m)) {
      if (!delivered_through_ || m.seq() > *delivered_through_) delivered_through_ = m.seq();
      continue;
    }
    if (!seen_.emplace(m.t_s(), m.source(), m.seq()).second) continue;  // a republished one
    batch.push_back(from_wire(m));
  }
  if (gated_) {  // applied with the state they belong to (publish_next_state)
    batch_.insert(batch_.end(), batch.begin(), batch.end());
    return;
  }
  measurements_since_state_ += static_cast<uint32_t>(batch.size());
  if (!batch.empty()) estimator_->add(batch);  // late ones are applied at their stamps
}

bool TwinService::publish_next_state() {
  if (gated_) {
    const uint64_t k = current().seq;
    if (!delivered_through_ || *delivered_through_ < k) return false;  // the plant's delivery of t_k
    if (journal_ && !replaying_) {
      std::vector<std::string> lines;
      for (const auto& m : batch_) lines.push_back(measurement_line(m));
      lines.push_back("S " + std::to_string(k));
      journal_->append(lines);  // on disk before anyone can act on the state
    }
    measurements_since_state_ = static_cast<uint32_t>(batch_.size());
    if (!batch_.empty()) estimator_->add(batch_);
    batch_.clear();
  }
  publish_state(false);
  return true;
}

void TwinService::journal_applied(const despin::PulseResult* r) {
  AppliedPulse p;
  p.seq = current().seq;
  if (r != nullptr) {
    p.kind = r->held() ? 'h' : 'f';
    const auto& d = r->delta_L_N_kgm2_s();
    p.delta_L_N_kgm2_s = Vec3(d[0], d[1], d[2]);
    p.energy_fired_J = r->energy_fired_J();
  }
  journal_->append({applied_line(p)});
}

void TwinService::resume_from_journal() {
  journal_.emplace(options_.checkpoint_path, std::string(kName) + " " + shell_.target_id() + " " + scenario_hash_);
  if (journal_->other_run())
    std::cerr << shell_.name() << ": " << options_.checkpoint_path << " belonged to another run; starting afresh"
              << std::endl;
  replaying_ = true;
  state_pending_ = true;  // the state before pulse 0 is not published yet
  size_t n = 1;
  for (const std::string& line : journal_->entries()) {
    ++n;
    const auto fail = [&](const std::string& what) {
      return std::runtime_error(options_.checkpoint_path + ": line " + std::to_string(n) + ": " + what);
    };
    if (line.rfind("M ", 0) == 0) {
      const mission::RotationMeasurement m = measurement_from_line(line, n);
      seen_.emplace(m.t_s, m.source, m.seq);
      batch_.push_back(m);
    } else if (line.rfind("S ", 0) == 0) {
      if (!state_pending_ || std::stoull(line.substr(2)) != current().seq) throw fail("state out of order");
      delivered_through_ = current().seq;
      publish_next_state();
      state_pending_ = false;
    } else {
      const AppliedPulse p = applied_from_line(line, n);
      if (state_pending_ || p.seq != current().seq) throw fail("pulse out of order");
      despin::PulseResult r;
      r.seq(p.seq);
      r.held(p.kind == 'h');
      for (int i = 0; i < 3; ++i) r.delta_L_N_kgm2_s()[i] = p.delta_L_N_kgm2_s[i];
      r.energy_fired_J(p.energy_fired_J);
      apply(p.kind == 'n' ? nullptr : &r);
      state_pending_ = true;
    }
  }
  replaying_ = false;
  if (!journal_->entries().empty())
    std::cerr << shell_.name() << ": resuming from " << options_.checkpoint_path << " at seq " << current().seq
              << " (" << pulses_applied_ << " pulses applied, "
              << (state_pending_ ? "waiting for the plant's delivery" : "its state published again") << ")"
              << std::endl;
  if (!state_pending_) publish_state(true);             // the dead twin may not have sent it
  else if (publish_next_state()) state_pending_ = false;  // the first state of a fresh run
}

}  // namespace despin::services
