// Fuzzes the MAVLink 2 frame parser and payload decoder (the PX4 link's input): the bytes fed in
// two pieces at a split point the input chooses; every frame it returns is decoded.
#include "flyaware/mavlink/mavlink.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flyaware::mavlink;
  FrameParser parser;
  const size_t split = size > 0 ? data[0] % (size + 1) : 0;
  for (const auto& part : {std::make_pair(data, split), std::make_pair(data + split, size - split)})
    for (const Frame& f : parser.feed(part.first, part.second))
      (void)decodePayload(*find(f.msgid), f.payload);
  return 0;
}
