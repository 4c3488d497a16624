// Text from users, plugins and files shown to people. In a terminal and in table.md a
// control character (an escape sequence, a carriage return, a newline inside a label) is
// written as a visible escape, never raw: a name cannot recolour the terminal or add a row.
#pragma once

#include <string>
#include <string_view>

namespace hebbsim {

// `s` with every control character (C0 — but newline and tab when `keep_lines` — DEL, C1)
// and every byte that is not part of valid UTF-8 written as \n, \r, \t, \e or \xHH.
std::string printable(std::string_view s, bool keep_lines = false);

// A cell of a Markdown table: printable on one line, its '|' escaped.
std::string markdown_cell(std::string_view s);

// From now on every byte written to std::cout and std::cerr goes through printable
// (newlines and tabs kept): the one place hebbsim's terminal output is escaped.
void escape_terminal_output();

}  // namespace hebbsim
