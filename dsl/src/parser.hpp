#pragma once
// Entry points of the grammar (parser.cpp, the only translation unit that includes X3 rules).
#include <string_view>

#include "ast.hpp"
#include "scn/dsl/diagnostics.hpp"

namespace scn::dsl {

// Deepest nesting the grammar accepts (parentheses, brackets, `not`, unary `-`, `elapsed`,
// trigger groups, blocks); deeper input is an L01 error at the opening token, not a stack
// overflow.
inline constexpr int kMaxNesting = 100;

// Parses a whole file, statement by statement; after a syntax error it skips to the next
// line that starts a statement, so several errors are reported per run.
ast::File parse_file(std::string_view text, int file_index, Diagnostics& diags);

// Parses one expression (for `--set name=value`); false on syntax error.
bool parse_expression(std::string_view text, ast::Expr& out, std::string& error);

}  // namespace scn::dsl
