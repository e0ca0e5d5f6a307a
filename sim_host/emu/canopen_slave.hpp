// The CiA 301 slave side shared by the emulated drives and the localization node: an object
// dictionary (OdTable with the PDO write rules of PdoConfigGuard and the SYNC objects' rules), the expedited
// SDO server (NMT pre-operational and operational only), the NMT slave state machine with the boot-up frame,
// the heartbeat producer (0x1017), and up to two TPDOs / RPDOs configured from the dictionary when the node
// enters operational. Host code: the dictionary is built once at set-up.
//
// What a slave watches on its own, on the node's time (set_time / process_timers: the SYNC count in lock-step,
// a wall clock in real-time runs, docs/hil.md):
//   - the heartbeat consumer 0x1016 sub 1 (producer node << 16 | time ms): monitoring starts with the first
//     heartbeat of that node after the entry was written; a gap longer than the time is reported once (EMCY
//     0x8130, on_connection_lost()) until the next heartbeat;
//   - the deadline of each RPDO with an event timer (sub 5, ms; CiA 301 deadline monitoring): armed by the first
//     reception after the PDO became valid, a gap longer than the timer is reported once (EMCY 0x8250,
//     on_connection_lost()) until the next reception;
//   - the SYNC: its length must match 0x1019 (1 byte with a counter when 0x1019 > 1, none when 0), as
//     CANopenNode checks; a SYNC of the wrong length is not processed and gets EMCY 0x8240 (once, until a
//     SYNC of the right length comes). A synchronous RPDO received later than the SYNC window 0x1007 after the
//     last SYNC is discarded (counted).
// 0x1019 can be written only while 0x1006 is 0 (abort 0x08000022), and only 0 or 2..240 (0x06090030).
#pragma once

#include <cstdint>
#include <vector>

#include "canopen/301/heartbeat_producer.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/301/object_dictionary.hpp"
#include "canopen/301/pdo.hpp"
#include "canopen/301/sdo_server.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::emu {

/// EMCY error codes of the slaves (CiA 301).
namespace emcy_code {
inline constexpr std::uint16_t kHeartbeatLost = 0x8130;     ///< life guard or heartbeat error
inline constexpr std::uint16_t kSyncLength = 0x8240;        ///< unexpected SYNC data length
inline constexpr std::uint16_t kRpdoTimeout = 0x8250;       ///< RPDO timeout (deadline monitoring)
}  // namespace emcy_code

/// Why a slave lost its master.
enum class ConnectionLoss : std::uint8_t { kHeartbeat, kRpdoDeadline };

class CanopenSlave {
 public:
  static constexpr int kPdos = 2;

  explicit CanopenSlave(std::uint8_t node);
  virtual ~CanopenSlave() = default;
  CanopenSlave(const CanopenSlave&) = delete;
  CanopenSlave& operator=(const CanopenSlave&) = delete;

  std::uint8_t node() const { return node_; }
  canopen::NmtState nmt() const { return nmt_; }
  canopen::OdTable& od() { return od_; }
  const canopen::OdTable& od() const { return od_; }

  /// NMT, SDO, heartbeat (for the consumer) and RPDO frames; true when the frame was for this node.
  bool on_frame(const hal::CanFrame& frame, canopen::FrameSink& sink);
  /// A SYNC: false (and EMCY 0x8240 once) when its length does not match 0x1019; the node then ignores it.
  bool accept_sync(const canopen::SyncMessage& sync, canopen::FrameSink& sink);
  /// Synchronous RPDOs latched before this SYNC are applied (CiA 301: actuate at the SYNC).
  void latch_on_sync();
  /// Heartbeat when due at node time now_us.
  void heartbeat(std::uint64_t now_us, canopen::FrameSink& sink);
  /// The node's own supervision at now_us: the heartbeat consumer and the RPDO deadlines (see above).
  void process_timers(std::uint64_t now_us, canopen::FrameSink& sink);
  /// TPDO n (1..kPdos) if its transmission type makes it due on this SYNC; true when sent.
  bool tpdo_on_sync(int n, const canopen::SyncMessage& sync, canopen::FrameSink& sink);
  /// The node's time (set when frames arrive and at every SYNC): the heartbeat producer counts from it, the
  /// consumer and the deadlines stamp receptions with it.
  void set_time(std::uint64_t now_us) { now_us_ = now_us; }
  std::uint64_t time_us() const { return now_us_; }

  /// The heartbeat consumer's entry (0x1016 sub 1): the producer watched, its time (0: not used).
  std::uint8_t consumer_node() const;
  std::uint16_t consumer_time_ms() const;
  /// When the watched producer's last heartbeat arrived (node time), and whether monitoring runs.
  std::uint64_t consumer_last_us() const { return consumer_last_us_; }
  bool consumer_armed() const { return consumer_armed_; }
  /// Synchronous RPDOs discarded because they came after the SYNC window.
  std::uint64_t late_sync_rpdos() const { return late_sync_rpdos_; }

 protected:
  /// The dictionary's entries with their power-on values (called at every reset of the node).
  virtual void build_dictionary(std::vector<canopen::OdEntry>& entries) = 0;
  /// Reset node / communication: the application restarts (e.g. the CiA 402 device powers up).
  virtual void on_reset() {}
  /// RPDO n (1..kPdos) has been written into the dictionary.
  virtual void on_rpdo(int /*n*/) {}
  /// NMT state changed (after the PDOs were configured for operational).
  virtual void on_nmt(canopen::NmtState /*state*/) {}
  /// The node lost its master (after its EMCY): a drive applies its abort connection option 0x6007.
  /// deadline_us: when the timer expired (node time).
  virtual void on_connection_lost(ConnectionLoss /*why*/, std::uint64_t /*deadline_us*/, canopen::FrameSink& /*sink*/) {}
  /// False: the node refuses dummy entries in its PDO mappings (abort 0x06040041), as devices without dummy
  /// mapping do.
  virtual bool accepts_dummy_mapping() const { return true; }
  /// Adds PDO communication/mapping entries for PDO n (RPDO or TPDO) with the given default COB-ID.
  static void add_pdo_entries(std::vector<canopen::OdEntry>& e, bool tpdo, int n, std::uint32_t cob_id);
  /// The communication objects every node has: 0x1006, 0x1007, 0x1016 (one entry), 0x1017, 0x1019 (0).
  static void add_communication_entries(std::vector<canopen::OdEntry>& e);
  void reset_dictionary();
  /// One object of the node's own dictionary that the application reads or writes every cycle: found at its first
  /// use after each reset of the dictionary, then used without a lookup. get() and set() are OdTable::get / set.
  struct Object {
    std::uint16_t index;
    std::uint8_t sub;
    mutable canopen::OdEntry* entry = nullptr;
    mutable std::uint32_t generation = 0;  ///< the dictionary's generation entry belongs to (0: not yet found)
  };
  std::uint32_t get(const Object& o) const { return value_of(resolve(o)); }
  bool set(const Object& o, std::uint32_t value) {
    canopen::OdEntry* e = resolve(o);
    if (e == nullptr) return false;
    canopen::OdTable::assign(*e, value);
    return true;
  }
  /// EMCY with code (error register 0x11: generic + communication), in pre-operational and operational only.
  void send_emcy(std::uint16_t code, canopen::FrameSink& sink);

 private:
  /// A PDO as configured when the node entered operational, with its mapped objects bound to the dictionary's
  /// entries (the mapping cannot change while the PDO is valid, the entries do not move until the next reset):
  /// the PDOs of every cycle then read and write their objects without a lookup.
  struct Pdo {
    canopen::PdoCommParams comm;
    canopen::PdoMapping map;
    bool valid = false;
    canopen::PdoLayout layout;  ///< of map
    /// Per mapping entry: the object, or nullptr for a dummy entry and for one that cannot be transferred as mapped
    /// (absent, not mappable with that length, or write-only in a TPDO).
    canopen::OdEntry* bound[canopen::kMaxPdoEntries] = {};
    bool transferable = false;  ///< every non-dummy entry bound (TPDO: sent; RPDO: written up to the first gap)
  };
  void bind(Pdo& pdo, bool tpdo);
  /// encode_pdo_from_od / decode_pdo_to_od through the bound entries: the same frames, writes and results.
  bool encode_tpdo(const Pdo& pdo, hal::CanFrame& out) const;
  bool decode_rpdo(const Pdo& pdo, const hal::CanFrame& frame);
  static std::uint32_t value_of(const canopen::OdEntry* e) { return e != nullptr ? e->value : 0u; }
  canopen::OdEntry* resolve(const Object& o) const {
    if (o.generation != generation_) {
      o.entry = const_cast<canopen::OdTable&>(od_).find(o.index, o.sub);
      o.generation = generation_;
    }
    return o.entry;
  }
  /// The PDO rules and the SYNC objects' rules; watches 0x1016 (a new entry restarts its monitoring).
  class Hook final : public canopen::OdWriteHook {
   public:
    explicit Hook(CanopenSlave& slave) : slave_(slave) {}
    canopen::SdoAbortCode before_write(const canopen::OdTable& od, const canopen::OdEntry& entry,
                                       std::uint32_t value) override;
    void after_write(canopen::OdTable& od, const canopen::OdEntry& entry) override;

   private:
    CanopenSlave& slave_;
    canopen::PdoConfigGuard pdo_;
  };
  void configure_pdos();

  std::uint8_t node_;
  std::vector<canopen::OdEntry> entries_;
  canopen::OdTable od_{nullptr, 0};
  std::uint32_t generation_ = 0;  ///< counts the resets of the dictionary (Object's entries belong to one)
  // the communication objects the node reads on every frame, SYNC and timer check
  Object sync_window_{canopen::od::kSynchronousWindowLength, 0};
  Object consumer_entry_{canopen::od::kConsumerHeartbeatTime, 1};
  Object sync_overflow_{canopen::od::kSyncCounterOverflow, 0};
  static_assert(kPdos == 2, "one event-timer object per RPDO below");
  Object rpdo_timer_[kPdos] = {{canopen::od::kRpdoComm, canopen::od::kPdoEventTimerSub},
                               {canopen::od::kRpdoComm + 1, canopen::od::kPdoEventTimerSub}};
  Hook hook_{*this};
  canopen::SdoServer server_;
  canopen::NmtState nmt_ = canopen::NmtState::kBootUp;
  canopen::HeartbeatProducer heartbeat_;
  std::uint64_t now_us_ = 0;
  Pdo tpdo_[kPdos];
  Pdo rpdo_[kPdos];
  canopen::TpdoSyncScheduler tpdo_sched_[kPdos];
  canopen::RpdoSyncLatch rpdo_latch_[kPdos];
  // supervision
  bool consumer_armed_ = false;
  bool consumer_expired_ = false;
  std::uint64_t consumer_last_us_ = 0;
  bool rpdo_armed_[kPdos] = {false, false};
  bool rpdo_expired_[kPdos] = {false, false};
  std::uint64_t rpdo_last_us_[kPdos] = {0, 0};
  bool sync_length_error_ = false;
  bool synced_ = false;
  std::uint64_t last_sync_us_ = 0;
  std::uint64_t late_sync_rpdos_ = 0;
};

}  // namespace skid::emu
