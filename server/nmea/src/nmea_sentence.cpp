#include "lastmile/nmea/nmea_sentence.hpp"

#include <cstdio>

#include "lastmile/core/assert.hpp"

namespace lastmile::nmea {

std::uint8_t nmea_checksum(std::string_view body) {
  std::uint8_t sum = 0;
  for (char c : body) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::string make_sentence(char start, std::string_view body) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const std::uint8_t sum = nmea_checksum(body);
  std::string out;
  out.reserve(body.size() + 6);
  out.push_back(start);
  out.append(body);
  out.push_back('*');
  out.push_back(kHex[sum >> 4]);
  out.push_back(kHex[sum & 0x0F]);
  out.append("\r\n");
  return out;
}

std::vector<std::string> ais_sentences(std::string_view payload, int fill_bits, bool own_ship,
                                       AisChannel channel, int sequence_id) {
  LASTMILE_DEMAND(fill_bits >= 0 && fill_bits <= 5, "fill bits must be 0-5");
  LASTMILE_DEMAND(sequence_id >= 0 && sequence_id <= 9, "sequence id must be 0-9");
  const std::size_t count =
      payload.empty() ? 1 : (payload.size() + kMaxAisPayloadChars - 1) / kMaxAisPayloadChars;
  LASTMILE_DEMAND(count <= 9, "AIS payload needs more than nine sentences");
  std::vector<std::string> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view part = payload.substr(i * kMaxAisPayloadChars, kMaxAisPayloadChars);
    char head[48];  // room for any two size_t (count <= 9 is checked above)
    std::snprintf(head, sizeof head, "AIVD%c,%zu,%zu,", own_ship ? 'O' : 'M', count, i + 1);
    std::string body(head);
    if (count > 1) body.push_back(static_cast<char>('0' + sequence_id));
    body.push_back(',');
    body.push_back(channel == AisChannel::kA ? 'A' : 'B');
    body.push_back(',');
    body.append(part);
    body.push_back(',');
    body.push_back(static_cast<char>('0' + (i + 1 == count ? fill_bits : 0)));
    out.push_back(make_sentence('!', body));
  }
  return out;
}

}  // namespace lastmile::nmea
