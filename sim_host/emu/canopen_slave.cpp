#include "emu/canopen_slave.hpp"

namespace skid::emu {

using canopen::NmtState;
using canopen::OdAccess;
using canopen::OdEntry;

CanopenSlave::CanopenSlave(std::uint8_t node) : node_(node), server_(od_, node) {}

void CanopenSlave::add_pdo_entries(std::vector<OdEntry>& e, bool tpdo, int n, std::uint32_t cob_id) {
  const std::uint16_t comm = static_cast<std::uint16_t>((tpdo ? 0x1800 : 0x1400) + n - 1);
  const std::uint16_t map = static_cast<std::uint16_t>(comm + 0x200);
  e.push_back({comm, 1, 4, OdAccess::kReadWrite, false, 0x80000000u | cob_id});
  e.push_back({comm, 2, 1, OdAccess::kReadWrite, false, 255});
  if (tpdo) e.push_back({comm, 6, 1, OdAccess::kReadWrite, false, 0});
  e.push_back({map, 0, 1, OdAccess::kReadWrite, false, 0});
  for (std::uint8_t s = 1; s <= 8; ++s) e.push_back({map, s, 4, OdAccess::kReadWrite, false, 0});
}

void CanopenSlave::reset_dictionary() {
  entries_.clear();
  build_dictionary(entries_);
  od_ = canopen::OdTable(entries_.data(), entries_.size());
  od_.set_hook(&guard_);
  for (int i = 0; i < kPdos; ++i) tpdo_[i].valid = rpdo_[i].valid = false;
}

void CanopenSlave::configure_pdos() {
  for (int i = 0; i < kPdos; ++i) {
    const auto n = static_cast<std::uint16_t>(i);
    Pdo& t = tpdo_[i];
    t.valid = canopen::read_pdo_config(od_, static_cast<std::uint16_t>(0x1800 + n), static_cast<std::uint16_t>(0x1A00 + n),
                                       t.comm, t.map) &&
              t.comm.enabled() && t.map.count > 0;
    if (t.valid) tpdo_sched_[i].configure(t.comm.transmission_type, t.comm.sync_start);
    Pdo& r = rpdo_[i];
    r.valid = canopen::read_pdo_config(od_, static_cast<std::uint16_t>(0x1400 + n), static_cast<std::uint16_t>(0x1600 + n),
                                       r.comm, r.map) &&
              r.comm.enabled() && r.map.count > 0;
    if (r.valid) rpdo_latch_[i].configure(r.comm.transmission_type);
  }
  heartbeat_.configure(node_, static_cast<std::uint16_t>(od_.get(0x1017, 0)));
  heartbeat_.start(now_us_);
}

bool CanopenSlave::on_frame(const hal::CanFrame& frame, canopen::FrameSink& sink) {
  canopen::NmtRequest req;
  if (canopen::decode_nmt(frame, req)) {
    if (!req.addresses(node_)) return false;
    bool boot = false;
    const NmtState before = nmt_;
    nmt_ = canopen::nmt_next_state(nmt_, req.command, &boot);
    if (boot) {
      reset_dictionary();
      on_reset();
      sink.send(canopen::encode_boot_up(node_), hal::kNoTxDeadline);
    }
    if (nmt_ == NmtState::kOperational && before != NmtState::kOperational) configure_pdos();
    if (nmt_ != before || boot) on_nmt(nmt_);
    return true;
  }
  if (nmt_ == NmtState::kPreOperational || nmt_ == NmtState::kOperational) {
    if (server_.on_frame(frame, sink)) return true;
  }
  if (nmt_ != NmtState::kOperational || frame.is_remote() || frame.is_extended()) return false;
  for (int i = 0; i < kPdos; ++i) {
    if (!rpdo_[i].valid || frame.identifier() != rpdo_[i].comm.can_id()) continue;
    if (rpdo_latch_[i].on_frame(frame)) {
      if (canopen::decode_pdo_to_od(rpdo_[i].map, frame, od_) == 0) on_rpdo(i + 1);
    }
    return true;
  }
  return false;
}

void CanopenSlave::latch_on_sync() {
  if (nmt_ != NmtState::kOperational) return;
  for (int i = 0; i < kPdos; ++i) {
    hal::CanFrame f;
    if (rpdo_[i].valid && rpdo_latch_[i].on_sync(f) && canopen::decode_pdo_to_od(rpdo_[i].map, f, od_) == 0) on_rpdo(i + 1);
  }
}

void CanopenSlave::heartbeat(std::uint64_t now_us, canopen::FrameSink& sink) {
  now_us_ = now_us;
  if (nmt_ == NmtState::kBootUp) return;
  heartbeat_.process(now_us, nmt_, sink);
}

bool CanopenSlave::tpdo_on_sync(int n, const canopen::SyncMessage& sync, canopen::FrameSink& sink) {
  Pdo& t = tpdo_[n - 1];
  if (nmt_ != NmtState::kOperational || !t.valid) return false;
  if (!tpdo_sched_[n - 1].on_sync(sync.has_counter, sync.counter)) return false;
  hal::CanFrame out;
  if (canopen::encode_pdo_from_od(t.map, od_, t.comm.can_id(), out) != 0) return false;
  sink.send(out, hal::kNoTxDeadline);  // the emulated nodes send their PDOs without a deadline
  return true;
}

}  // namespace skid::emu
