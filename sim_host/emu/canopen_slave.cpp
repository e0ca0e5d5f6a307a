#include "emu/canopen_slave.hpp"

#include <algorithm>

#include "canopen/301/cob_id.hpp"
#include "canopen/301/emcy.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::emu {

using canopen::NmtState;
using canopen::OdAccess;
using canopen::OdEntry;
namespace od = canopen::od;

CanopenSlave::CanopenSlave(std::uint8_t node) : node_(node), server_(od_, node) {}

void CanopenSlave::add_pdo_entries(std::vector<OdEntry>& e, bool tpdo, int n, std::uint32_t cob_id) {
  const std::uint16_t comm = static_cast<std::uint16_t>((tpdo ? 0x1800 : 0x1400) + n - 1);
  const std::uint16_t map = static_cast<std::uint16_t>(comm + 0x200);
  e.push_back({comm, 1, 4, OdAccess::kReadWrite, false, 0x80000000u | cob_id});
  e.push_back({comm, 2, 1, OdAccess::kReadWrite, false, 255});
  if (!tpdo) e.push_back({comm, od::kPdoEventTimerSub, 2, OdAccess::kReadWrite, false, 0});  // deadline monitoring
  if (tpdo) e.push_back({comm, 6, 1, OdAccess::kReadWrite, false, 0});
  e.push_back({map, 0, 1, OdAccess::kReadWrite, false, 0});
  for (std::uint8_t s = 1; s <= 8; ++s) e.push_back({map, s, 4, OdAccess::kReadWrite, false, 0});
}

void CanopenSlave::add_communication_entries(std::vector<OdEntry>& e) {
  e.push_back({od::kCommunicationCyclePeriod, 0, 4, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kSynchronousWindowLength, 0, 4, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kConsumerHeartbeatTime, 0, 1, OdAccess::kReadOnly, false, 1});
  e.push_back({od::kConsumerHeartbeatTime, 1, 4, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kHeartbeatProducer, 0, 2, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kSyncCounterOverflow, 0, 1, OdAccess::kReadWrite, false, 0});  // CANopenNode's default: no counter
}

canopen::SdoAbortCode CanopenSlave::Hook::before_write(const canopen::OdTable& od, const OdEntry& entry,
                                                       std::uint32_t value) {
  if (entry.index == od::kSyncCounterOverflow) {
    if (od.get(od::kCommunicationCyclePeriod, 0) != 0) return canopen::sdo_abort::kDeviceState;
    if (!canopen::is_valid_sync_counter_overflow(value)) return canopen::sdo_abort::kValueRange;
    return canopen::sdo_abort::kNone;
  }
  const bool mapping_entry = ((entry.index >= 0x1600 && entry.index <= 0x17FF) ||
                              (entry.index >= 0x1A00 && entry.index <= 0x1BFF)) && entry.sub >= 1;
  if (mapping_entry && !slave_.accepts_dummy_mapping() && canopen::PdoMapEntry::from_raw(value).is_dummy())
    return canopen::sdo_abort::kNotMappable;
  return pdo_.before_write(od, entry, value);
}

void CanopenSlave::Hook::after_write(canopen::OdTable& /*od*/, const OdEntry& entry) {
  if (entry.index == od::kConsumerHeartbeatTime) {
    slave_.consumer_armed_ = false;  // monitoring starts again with the next heartbeat
    slave_.consumer_expired_ = false;
  }
}

void CanopenSlave::reset_dictionary() {
  entries_.clear();
  build_dictionary(entries_);
  // in (index, sub) order: the dictionary's lookups (every PDO, every SYNC) are then a binary search
  std::stable_sort(entries_.begin(), entries_.end(), [](const OdEntry& a, const OdEntry& b) {
    return a.index != b.index ? a.index < b.index : a.sub < b.sub;
  });
  od_ = canopen::OdTable(entries_.data(), entries_.size());
  ++generation_;
  od_.set_hook(&hook_);
  for (int i = 0; i < kPdos; ++i) {
    tpdo_[i].valid = rpdo_[i].valid = false;
    rpdo_armed_[i] = rpdo_expired_[i] = false;
  }
  consumer_armed_ = consumer_expired_ = false;
  sync_length_error_ = false;
  synced_ = false;
}

void CanopenSlave::configure_pdos() {
  for (int i = 0; i < kPdos; ++i) {
    const auto n = static_cast<std::uint16_t>(i);
    Pdo& t = tpdo_[i];
    t.valid = canopen::read_pdo_config(od_, static_cast<std::uint16_t>(0x1800 + n), static_cast<std::uint16_t>(0x1A00 + n),
                                       t.comm, t.map) &&
              t.comm.enabled() && t.map.count > 0;
    if (t.valid) tpdo_sched_[i].configure(t.comm.transmission_type, t.comm.sync_start);
    bind(t, true);
    Pdo& r = rpdo_[i];
    r.valid = canopen::read_pdo_config(od_, static_cast<std::uint16_t>(0x1400 + n), static_cast<std::uint16_t>(0x1600 + n),
                                       r.comm, r.map) &&
              r.comm.enabled() && r.map.count > 0;
    if (r.valid) rpdo_latch_[i].configure(r.comm.transmission_type);
    bind(r, false);
    rpdo_armed_[i] = rpdo_expired_[i] = false;
  }
  heartbeat_.configure(node_, static_cast<std::uint16_t>(od_.get(od::kHeartbeatProducer, 0)));
  heartbeat_.start(now_us_);
}

void CanopenSlave::bind(Pdo& pdo, bool tpdo) {
  pdo.transferable = pdo.valid;
  for (int i = 0; i < canopen::kMaxPdoEntries; ++i) pdo.bound[i] = nullptr;
  pdo.layout = canopen::pdo_layout(pdo.map);
  if (!pdo.valid) return;
  for (int i = 0; i < pdo.map.count; ++i) {
    const canopen::PdoMapEntry& m = pdo.map.entries[i];
    if (m.is_dummy()) continue;
    // the checks of encode_pdo_from_od / decode_pdo_to_od, on properties fixed when the dictionary was built
    OdEntry* e = od_.find(m.index, m.sub);
    const bool ok = e != nullptr && od_.mappable_bits(m.index, m.sub) == m.bits &&
                    (tpdo ? e->access != OdAccess::kWriteOnly : m.bits % 8 == 0);
    pdo.bound[i] = ok ? e : nullptr;
    pdo.transferable = pdo.transferable && ok;
  }
}

bool CanopenSlave::encode_tpdo(const Pdo& pdo, hal::CanFrame& out) const {
  if (!pdo.transferable) return false;  // encode_pdo_from_od would abort at the entry that is not bound
  std::uint64_t values[canopen::kMaxPdoEntries] = {};
  for (int i = 0; i < pdo.map.count; ++i)
    if (pdo.bound[i] != nullptr) values[i] = pdo.bound[i]->value;
  return canopen::encode_pdo(pdo.layout, values, pdo.comm.can_id(), out);
}

bool CanopenSlave::decode_rpdo(const Pdo& pdo, const hal::CanFrame& frame) {
  std::uint64_t values[canopen::kMaxPdoEntries] = {};
  if (!canopen::decode_pdo(pdo.layout, frame, values)) return false;
  for (int i = 0; i < pdo.map.count; ++i) {
    const canopen::PdoMapEntry& m = pdo.map.entries[i];
    if (m.is_dummy()) continue;
    if (pdo.bound[i] == nullptr) return false;  // the entries before it stay written, as with decode_pdo_to_od
    if (od_.write_entry(*pdo.bound[i], static_cast<std::uint32_t>(values[i]), static_cast<std::uint8_t>(m.bits / 8)) !=
        canopen::sdo_abort::kNone)
      return false;
  }
  return true;
}

std::uint8_t CanopenSlave::consumer_node() const { return static_cast<std::uint8_t>(get(consumer_entry_) >> 16); }

std::uint16_t CanopenSlave::consumer_time_ms() const {
  return static_cast<std::uint16_t>(get(consumer_entry_) & 0xFFFFu);
}

void CanopenSlave::send_emcy(std::uint16_t code, canopen::FrameSink& sink) {
  if (nmt_ != NmtState::kPreOperational && nmt_ != NmtState::kOperational) return;
  canopen::EmcyMessage m;
  m.node = node_;
  m.error_code = code;
  m.error_register = 0x11;  // generic error, communication error
  sink.send(canopen::encode_emcy(m), hal::kNoTxDeadline);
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
  canopen::HeartbeatMessage hb;
  if (canopen::decode_heartbeat(frame, hb)) {
    if (consumer_time_ms() != 0 && hb.node == consumer_node() && nmt_ != NmtState::kBootUp) {
      consumer_armed_ = true;
      consumer_expired_ = false;
      consumer_last_us_ = now_us_;
    }
    return false;  // heartbeats are for every consumer
  }
  if (nmt_ == NmtState::kPreOperational || nmt_ == NmtState::kOperational) {
    if (server_.on_frame(frame, sink)) return true;
  }
  if (nmt_ != NmtState::kOperational || frame.is_remote() || frame.is_extended()) return false;
  for (int i = 0; i < kPdos; ++i) {
    if (!rpdo_[i].valid || frame.identifier() != rpdo_[i].comm.can_id()) continue;
    rpdo_armed_[i] = true;
    rpdo_expired_[i] = false;
    rpdo_last_us_[i] = now_us_;
    const std::uint32_t window_us = get(sync_window_);
    if (canopen::is_synchronous(rpdo_[i].comm.transmission_type) && window_us != 0 && synced_ &&
        now_us_ - last_sync_us_ > window_us) {
      ++late_sync_rpdos_;  // outside the SYNC window: discarded (CiA 301)
      return true;
    }
    if (rpdo_latch_[i].on_frame(frame)) {
      if (decode_rpdo(rpdo_[i], frame)) on_rpdo(i + 1);
    }
    return true;
  }
  return false;
}

bool CanopenSlave::accept_sync(const canopen::SyncMessage& sync, canopen::FrameSink& sink) {
  if (nmt_ == NmtState::kBootUp) return false;
  const bool counter_expected = get(sync_overflow_) > 1;
  if (sync.has_counter != counter_expected) {
    if (!sync_length_error_) send_emcy(emcy_code::kSyncLength, sink);
    sync_length_error_ = true;
    return false;
  }
  sync_length_error_ = false;
  synced_ = true;
  last_sync_us_ = now_us_;
  return true;
}

void CanopenSlave::latch_on_sync() {
  if (nmt_ != NmtState::kOperational) return;
  for (int i = 0; i < kPdos; ++i) {
    hal::CanFrame f;
    if (rpdo_[i].valid && rpdo_latch_[i].on_sync(f) && decode_rpdo(rpdo_[i], f)) on_rpdo(i + 1);
  }
}

void CanopenSlave::heartbeat(std::uint64_t now_us, canopen::FrameSink& sink) {
  now_us_ = now_us;
  if (nmt_ == NmtState::kBootUp) return;
  heartbeat_.process(now_us, nmt_, sink);
}

void CanopenSlave::process_timers(std::uint64_t now_us, canopen::FrameSink& sink) {
  if (now_us > now_us_) now_us_ = now_us;
  if (nmt_ == NmtState::kBootUp) return;
  const std::uint64_t consumer_us = std::uint64_t{consumer_time_ms()} * 1000u;
  if (consumer_armed_ && !consumer_expired_ && consumer_us != 0 && now_us_ - consumer_last_us_ > consumer_us) {
    consumer_expired_ = true;
    send_emcy(emcy_code::kHeartbeatLost, sink);
    on_connection_lost(ConnectionLoss::kHeartbeat, consumer_last_us_ + consumer_us, sink);
  }
  if (nmt_ != NmtState::kOperational) return;  // RPDOs are processed in operational only
  for (int i = 0; i < kPdos; ++i) {
    const std::uint64_t timer_us = std::uint64_t{get(rpdo_timer_[i])} * 1000u;
    if (!rpdo_[i].valid || !rpdo_armed_[i] || rpdo_expired_[i] || timer_us == 0) continue;
    if (now_us_ - rpdo_last_us_[i] <= timer_us) continue;
    rpdo_expired_[i] = true;
    send_emcy(emcy_code::kRpdoTimeout, sink);
    on_connection_lost(ConnectionLoss::kRpdoDeadline, rpdo_last_us_[i] + timer_us, sink);
  }
}

bool CanopenSlave::tpdo_on_sync(int n, const canopen::SyncMessage& sync, canopen::FrameSink& sink) {
  Pdo& t = tpdo_[n - 1];
  if (nmt_ != NmtState::kOperational || !t.valid) return false;
  if (!tpdo_sched_[n - 1].on_sync(sync.has_counter, sync.counter)) return false;
  hal::CanFrame out;
  if (!encode_tpdo(t, out)) return false;
  sink.send(out, hal::kNoTxDeadline);  // the emulated nodes send their PDOs without a deadline
  return true;
}

}  // namespace skid::emu
