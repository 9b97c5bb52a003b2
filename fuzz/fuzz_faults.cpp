// Fuzzes the simulator's fault list (~faults: "imu_dropout@12.5:0.2,motor_weak@20=0.7"), and
// what the schedule gives at a few times.
#include "flyaware/sim/faults.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const flyaware::Result<flyaware::sim::FaultSchedule> s =
      flyaware::sim::FaultSchedule::parse(flyaware::fuzz::text(data, size));
  if (s)
    for (double t : {0.0, 1.0, 12.5, 1e6})
      (void)s.value().at(t).any();
  return 0;
}
