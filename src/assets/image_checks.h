// image_checks.h — what an encoded image must pass before stb_image sees it.
//
// - the format, from the first bytes: PNG or JPEG, the two glTF allows (and
//   the only two our stb_image is built with);
// - JPEG Huffman tables: stb_image 2.27 (Debian's libstb-dev) trusts the
//   code counts of a DHT segment and writes past its 256-entry tables when
//   they add up to more (nothings/stb#1289, fixed in 2.28). The check walks
//   the segments exactly the way stb_image does, so it sees every DHT that
//   stb_image would process, and refuses a table of more than 256 codes.
// Sizes are checked separately, from the header (third_party.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace gimbal {
namespace detail {

bool isPng(const std::uint8_t* bytes, std::size_t size);
bool isJpeg(const std::uint8_t* bytes, std::size_t size);

// Returns "" if no DHT segment stb_image would read defines more than 256
// codes in a table, else the problem.
std::string checkJpegHuffmanTables(const std::uint8_t* bytes, std::size_t size);

}  // namespace detail
}  // namespace gimbal
