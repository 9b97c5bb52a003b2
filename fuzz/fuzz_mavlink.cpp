// Fuzzes the MAVLink 2 frame parser and payload decoder and the PX4 link that reads their
// frames (the bridge's input from PX4): the bytes fed in two pieces at a split point the input
// chooses; every frame the parser returns is decoded, and the same bytes go through a Px4Link
// and a Px4Vehicle (the simulator's PX4), each polled after each piece (their answers).
#include "flyaware/mavlink/mavlink.h"
#include "flyaware/mavlink/px4_link.h"
#include "flyaware/mavlink/px4_vehicle.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flyaware::mavlink;
  FrameParser parser;
  flyaware::px4::Px4Link link{flyaware::px4::LinkConfig{}};
  flyaware::px4::Px4Vehicle vehicle{flyaware::px4::VehicleConfig{}};
  const size_t split = size > 0 ? data[0] % (size + 1) : 0;
  double t = 0.0;
  for (const auto& part :
       {std::make_pair(data, split), std::make_pair(data + split, size - split)}) {
    for (const Frame& f : parser.feed(part.first, part.second))
      (void)decodePayload(*find(f.msgid), f.payload);
    link.receive(part.first, part.second, t);
    (void)link.poll(t);
    vehicle.receive(part.first, part.second, t);
    (void)vehicle.poll(t);
    t += 0.5;
  }
  (void)link.takeImu();
  (void)link.takeOdometry();
  (void)link.takeEsc();
  return 0;
}
