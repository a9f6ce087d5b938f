#pragma once
/// \file UTF-8 as the program's text (names, paths, JSON) is: where a byte sequence is valid.
#include <cstddef>
#include <string_view>

namespace ardrone {

/// Length (1..4) of the valid UTF-8 sequence that starts at `at` (no overlong form, no
/// surrogate, at most U+10FFFF); 0 when the byte there starts none.
std::size_t utf8SequenceLength(std::string_view text, std::size_t at);

/// Every byte of `text` belongs to a valid UTF-8 sequence.
bool isValidUtf8(std::string_view text);

} // namespace ardrone
