// Line-by-line parsing of whitespace- and comma-separated text files, with errors that name the
// file, the 1-based line, the column and what was wrong.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::datasets::detail {

// The lines of `text` (split at '\n', a trailing '\r' removed), numbered from 1.
std::vector<std::string_view> split_lines(std::string_view text);
// Fields separated by runs of blanks/tabs, or by `separator` when it is not ' ' (kept empty fields).
std::vector<std::string_view> split_fields(std::string_view line, char separator = ' ');
std::string_view trim(std::string_view s);

// A finite double, or DATA_LOSS "<where>: <what> = '<text>' is not a number" (or "is not finite").
Result<double> parse_double(std::string_view text, const std::string& where, const std::string& what);
Result<long long> parse_integer(std::string_view text, const std::string& where, const std::string& what);

// Reads a whole file; NOT_FOUND naming the path when it cannot be opened.
Result<std::string> read_text_file(const std::string& path);

// "<origin> line <n>"
std::string line_ref(const std::string& origin, std::size_t line_number);

}  // namespace surround::datasets::detail
