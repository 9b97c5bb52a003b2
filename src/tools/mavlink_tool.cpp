// flyaware_mavlink encode|decode: the MAVLink 2 codec of flyaware/mavlink/mavlink.h on stdin and
// stdout, for checks against other MAVLink implementations (test/mavlink).
//   encode: one JSON object per line, {"msg": NAME, "seq", "sysid", "compid", "fields": {name:
//           number | [numbers] | text}} (null: NaN) -> the frame as hex, one per line.
//   decode: hex bytes (any line breaks; a stream may hold many frames, and bytes that are none)
//           -> one JSON object per frame {"msg", "msgid", "seq", "sysid", "compid", "fields"},
//           then {"counters": {...}}.
// Bad input (not JSON, an unknown message, a field that is not in it, odd hex) is an error line
// on stderr and exit status 2.
#include <nlohmann/json.hpp>

#include <cctype>
#include <iostream>
#include <limits>
#include <string>

#include "flyaware/mavlink/mavlink.h"

namespace {

using flyaware::mavlink::Fields;
using flyaware::mavlink::MessageDef;

int fail(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 2;
}

int encode() {
  std::string line;
  int n = 0;
  while (std::getline(std::cin, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("msg") || !j["msg"].is_string())
      return fail("line " + std::to_string(n) + ": need a JSON object with \"msg\"");
    const MessageDef* def = flyaware::mavlink::find(j["msg"].get<std::string>());
    if (!def)
      return fail("line " + std::to_string(n) + ": unknown message " + j["msg"].dump());
    Fields fields;
    const nlohmann::json given = j.value("fields", nlohmann::json::object());
    if (!given.is_object())
      return fail("line " + std::to_string(n) + ": \"fields\" must be an object");
    for (const auto& [name, value] : given.items()) {
      bool known = false;
      for (const auto& fd : def->fields)
        known = known || fd.name == name;
      if (!known)
        return fail("line " + std::to_string(n) + ": " + def->name + " has no field " + name);
      const auto number = [](const nlohmann::json& v) {
        return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
      };
      if (value.is_string())
        fields.text[name] = value.get<std::string>();
      else if (value.is_number() || value.is_null())
        fields.numbers[name] = {number(value)};
      else if (value.is_array())
        for (const auto& v : value)
          fields.numbers[name].push_back(number(v));
      else
        return fail("line " + std::to_string(n) + ": field " + name + " is not a number or text");
    }
    const std::vector<std::uint8_t> frame = flyaware::mavlink::encodeFrame(
        *def, fields, static_cast<std::uint8_t>(j.value("seq", 0) & 0xFF),
        static_cast<std::uint8_t>(j.value("sysid", 1) & 0xFF),
        static_cast<std::uint8_t>(j.value("compid", 1) & 0xFF));
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (std::uint8_t b : frame) {
      out += hex[b >> 4];
      out += hex[b & 15];
    }
    std::cout << out << "\n";
  }
  return 0;
}

int decode() {
  std::string digits;
  for (char c; std::cin.get(c);) {
    if (std::isxdigit(static_cast<unsigned char>(c)))
      digits += c;
    else if (!std::isspace(static_cast<unsigned char>(c)))
      return fail(std::string("not a hex digit: '") + c + "'");
  }
  if (digits.size() % 2)
    return fail("an odd number of hex digits");
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < digits.size(); i += 2)
    bytes.push_back(static_cast<std::uint8_t>(std::stoi(digits.substr(i, 2), nullptr, 16)));
  flyaware::mavlink::FrameParser parser;
  for (const auto& fr : parser.feed(bytes)) {
    const MessageDef* def = flyaware::mavlink::find(fr.msgid);
    const Fields fields = flyaware::mavlink::decodePayload(*def, fr.payload);
    nlohmann::json f = nlohmann::json::object();
    for (const auto& fd : def->fields) {
      if (fd.type == "char")
        f[fd.name] = fields.text.at(fd.name);
      else if (fd.array_length > 0)
        f[fd.name] = fields.numbers.at(fd.name);
      else
        f[fd.name] = fields.numbers.at(fd.name)[0];
    }
    std::cout << nlohmann::json{{"msg", def->name},  {"msgid", fr.msgid},   {"seq", fr.seq},
                                {"sysid", fr.sysid}, {"compid", fr.compid}, {"fields", f}}
                     .dump()
              << "\n";
  }
  const auto& c = parser.counters();
  std::cout << nlohmann::json{{"counters",
                               {{"frames", c.frames},
                                {"crc_errors", c.crc_errors},
                                {"unknown_ids", c.unknown_ids},
                                {"malformed", c.malformed},
                                {"mavlink1", c.mavlink1},
                                {"skipped_bytes", c.skipped_bytes}}}}
                   .dump()
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc == 2 ? argv[1] : "";
  if (cmd == "encode")
    return encode();
  if (cmd == "decode")
    return decode();
  return fail("usage: flyaware_mavlink encode|decode (JSON lines or hex on stdin)");
}
