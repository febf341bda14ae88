// Text from outside (a file's keys and values, command-line arguments, paths) made safe to
// echo in a message: every message Gimbal Lab prints is one line, whatever it quotes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gimbal {

// How much of an untrusted value a message quotes: enough to recognise it.
inline constexpr std::size_t kQuotedValueBytes = 64;
// The most of one message that is printed (a message quotes values, paths and lists).
inline constexpr std::size_t kMessageBytes = 2000;

// `text` with every control character escaped as C writes it (a newline becomes the two
// characters \n; ESC becomes \x1b; a byte that is not UTF-8 becomes \xff; the C1 controls and the
// Unicode line and paragraph separators become \u0085, \u2028, ...), cut at a character boundary to
// at most `maxBytes` bytes (at least 3), ending in "..." when it was longer. The result has no
// control characters, so applying it again with the same limit changes nothing.
std::string printable(std::string_view text, std::size_t maxBytes = kMessageBytes);

// A value for a message: 'text', printable and at most kQuotedValueBytes long; a value cut
// to fit says so and how long it was: 'xxx...' (cut from 100000 bytes).
std::string quoteValue(std::string_view text);

}  // namespace gimbal
