// CiA 402 state machine: the full transition table (every state x command), statusword and
// controlword codings, the device's automatic transitions, the master's enable and fault-reset logic.
#include <cstdint>

#include "canopen/402/cia402.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;
using S = Cia402State;
using C = Cia402Command;

TEST_GROUP(Cia402){};

TEST(Cia402, FullTransitionTable) {
  // Expected next state, written from the CiA 402 state diagram (transitions 2..11, 15, 16).
  const S O = S::kOperationEnabled;
  const S expect[8][8] = {
      //  none                  shutdown              switch on          disable voltage       quick stop            disable op         enable op            fault reset
      {S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn,
       S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn, S::kNotReadyToSwitchOn},
      {S::kSwitchOnDisabled, S::kReadyToSwitchOn, S::kSwitchOnDisabled, S::kSwitchOnDisabled, S::kSwitchOnDisabled,
       S::kSwitchOnDisabled, S::kSwitchOnDisabled, S::kSwitchOnDisabled},
      {S::kReadyToSwitchOn, S::kReadyToSwitchOn, S::kSwitchedOn, S::kSwitchOnDisabled, S::kSwitchOnDisabled,
       S::kSwitchedOn, O, S::kReadyToSwitchOn},
      {S::kSwitchedOn, S::kReadyToSwitchOn, S::kSwitchedOn, S::kSwitchOnDisabled, S::kSwitchOnDisabled,
       S::kSwitchedOn, O, S::kSwitchedOn},
      {O, S::kReadyToSwitchOn, S::kSwitchedOn, S::kSwitchOnDisabled, S::kQuickStopActive, S::kSwitchedOn, O, O},
      {S::kQuickStopActive, S::kQuickStopActive, S::kQuickStopActive, S::kSwitchOnDisabled, S::kQuickStopActive,
       S::kQuickStopActive, O, S::kQuickStopActive},
      {S::kFaultReactionActive, S::kFaultReactionActive, S::kFaultReactionActive, S::kFaultReactionActive,
       S::kFaultReactionActive, S::kFaultReactionActive, S::kFaultReactionActive, S::kFaultReactionActive},
      {S::kFault, S::kFault, S::kFault, S::kFault, S::kFault, S::kFault, S::kFault, S::kSwitchOnDisabled},
  };
  const std::uint8_t number[8][8] = {
      {0, 0, 0, 0, 0, 0, 0, 0},  {0, 2, 0, 0, 0, 0, 0, 0},   {0, 0, 3, 7, 7, 3, 3, 0}, {0, 6, 0, 10, 10, 0, 4, 0},
      {0, 8, 5, 9, 11, 5, 0, 0}, {0, 0, 0, 12, 0, 0, 16, 0}, {0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 15},
  };
  for (int s = 0; s < 8; ++s)
    for (int c = 0; c < 8; ++c) {
      const Cia402Transition t = cia402_transition(static_cast<S>(s), static_cast<C>(c));
      CHECK_TRUE(t.next == expect[s][c]);
      CHECK_EQUAL(number[s][c], t.number);
    }
  CHECK_EQUAL(4, cia402_transition(S::kReadyToSwitchOn, C::kEnableOperation).then_number);
}

TEST(Cia402, StatuswordPatterns) {
  CHECK(decode_statusword(0x0000) == S::kNotReadyToSwitchOn);
  CHECK(decode_statusword(0x0250) == S::kSwitchOnDisabled);
  CHECK(decode_statusword(0x0231) == S::kReadyToSwitchOn);
  CHECK(decode_statusword(0x0233) == S::kSwitchedOn);
  CHECK(decode_statusword(0x0237) == S::kOperationEnabled);
  CHECK(decode_statusword(0x0217) == S::kQuickStopActive);
  CHECK(decode_statusword(0x021F) == S::kFaultReactionActive);
  CHECK(decode_statusword(0x0218) == S::kFault);
  CHECK(decode_statusword(0x0001) == S::kUnknown);  // ready bit without quick-stop bit
  for (int s = 0; s < 8; ++s) {
    const StatuswordPattern p = statusword_pattern(static_cast<S>(s));
    CHECK(decode_statusword(p.value) == static_cast<S>(s));
    CHECK(decode_statusword(static_cast<std::uint16_t>(p.value | ~p.mask)) == static_cast<S>(s));  // x bits
  }
}

TEST(Cia402, ControlwordCodings) {
  CHECK_EQUAL(0x06, controlword_of(C::kShutdown));
  CHECK_EQUAL(0x07, controlword_of(C::kSwitchOn));
  CHECK_EQUAL(0x0F, controlword_of(C::kEnableOperation));
  CHECK_EQUAL(0x00, controlword_of(C::kDisableVoltage));
  CHECK_EQUAL(0x02, controlword_of(C::kQuickStop));
  CHECK_EQUAL(0x07, controlword_of(C::kDisableOperation));
  CHECK_EQUAL(0x80, controlword_of(C::kFaultReset));
  CHECK(command_of(0x06, 0) == C::kShutdown);
  CHECK(command_of(0x0E, 0) == C::kShutdown);  // bit 3 is x for shutdown
  CHECK(command_of(0x07, 0) == C::kSwitchOn);
  CHECK(command_of(0x0F, 0) == C::kEnableOperation);
  CHECK(command_of(0x0D, 0) == C::kDisableVoltage);
  CHECK(command_of(0x0B, 0) == C::kQuickStop);
  CHECK(command_of(0x80, 0x00) == C::kFaultReset);
  CHECK(command_of(0x80, 0x80) == C::kNone);  // no rising edge
}

TEST(Cia402, DeviceAutomaticTransitionsAndFaultPath) {
  Cia402Device d;
  CHECK(d.state() == S::kNotReadyToSwitchOn);
  d.on_controlword(0x06);
  CHECK(d.state() == S::kNotReadyToSwitchOn);
  d.power_up_complete();
  CHECK_EQUAL(0x0240, d.statusword());  // switch on disabled + remote
  d.on_controlword(0x06);
  d.on_controlword(0x07);
  d.on_controlword(0x0F);
  CHECK_TRUE(d.operation_enabled());
  CHECK_EQUAL(0x0237, d.statusword());
  d.raise_fault();
  CHECK(d.state() == S::kFaultReactionActive);
  d.on_controlword(0x80);
  CHECK(d.state() == S::kFaultReactionActive);
  d.fault_reaction_complete();
  CHECK(d.state() == S::kFault);
  d.on_controlword(0x00);
  d.on_controlword(0x80);
  CHECK(d.state() == S::kFault);  // fault still present
  d.set_fault_present(false);
  d.on_controlword(0x80);
  CHECK(d.state() == S::kFault);  // bit 7 held: no edge
  d.on_controlword(0x00);
  d.on_controlword(0x80);
  CHECK(d.state() == S::kSwitchOnDisabled);
}

TEST(Cia402, QuickStopOptionCodes) {
  Cia402Device to_disabled;
  to_disabled.power_up_complete();
  for (std::uint16_t cw : {std::uint16_t{0x06}, std::uint16_t{0x07}, std::uint16_t{0x0F}, std::uint16_t{0x02}}) to_disabled.on_controlword(cw);
  CHECK(to_disabled.state() == S::kQuickStopActive);
  CHECK_EQUAL(0x0217, to_disabled.statusword());
  to_disabled.on_controlword(0x0F);
  CHECK(to_disabled.state() == S::kQuickStopActive);  // 16 not allowed with codes 1..3
  to_disabled.quick_stop_complete();
  CHECK(to_disabled.state() == S::kSwitchOnDisabled);
  Cia402Device stays({true});
  stays.power_up_complete();
  for (std::uint16_t cw : {std::uint16_t{0x06}, std::uint16_t{0x07}, std::uint16_t{0x0F}, std::uint16_t{0x02}}) stays.on_controlword(cw);
  stays.quick_stop_complete();
  CHECK(stays.state() == S::kQuickStopActive);
  CHECK_EQUAL(16, stays.on_controlword(0x0F).number);
  CHECK_TRUE(stays.operation_enabled());
}

TEST(Cia402, MasterDrivesDeviceToOperationEnabledThroughFault) {
  Cia402Device d;
  Cia402Master m;
  m.set_retry_us(1000);
  d.power_up_complete();
  d.raise_fault();
  d.fault_reaction_complete();
  d.set_fault_present(false);
  std::uint16_t cw = 0;
  std::uint16_t sent[8] = {};
  int n = 0;
  for (std::uint64_t t = 0; t < 20 && !m.reached(); ++t) {
    if (m.on_statusword(d.statusword(), t * 10, cw)) {
      sent[n++] = cw;
      d.on_controlword(cw);
    }
  }
  CHECK_TRUE(m.reached());
  const std::uint16_t expect[4] = {0x80, 0x06, 0x07, 0x0F};
  CHECK_EQUAL(4, n);
  for (int i = 0; i < 4; ++i) CHECK_EQUAL(expect[i], sent[i]);
  CHECK_FALSE(m.on_statusword(d.statusword(), 1000000, cw));  // nothing more to send
}

TEST(Cia402, MasterRepeatsFaultResetWithAnEdge) {
  Cia402Master m;
  m.set_retry_us(1000);
  std::uint16_t cw = 0;
  CHECK_TRUE(m.on_statusword(0x0218, 0, cw));
  CHECK_EQUAL(0x80, cw);
  CHECK_FALSE(m.on_statusword(0x0218, 500, cw));
  CHECK_TRUE(m.on_statusword(0x0218, 1000, cw));
  CHECK_EQUAL(0x00, cw);  // bit 7 low first
  CHECK_TRUE(m.on_statusword(0x0218, 1001, cw));
  CHECK_EQUAL(0x80, cw);
  m.set_goal(Cia402Goal::kQuickStop);
  CHECK_TRUE(m.on_statusword(0x0237, 2000, cw));
  CHECK_EQUAL(0x02, cw);
}
