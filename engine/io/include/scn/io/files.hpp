#pragma once
// Result files: atomic writes, the one number format, and a results folder that never holds
// files of two runs side by side.
#include <stdexcept>
#include <string>
#include <vector>

namespace scn::io {

/// Writing a result failed (the message names the file and what to check).
class WriteError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Numbers in result files: 9 significant digits, as printf's %.9g writes them (the time
/// series have always been written so). append_number adds one to a line being built.
std::string format_number(double v);
void append_number(std::string& out, double v);

/// Writes `text` to `path` under a temporary name, then renames it into place.
void write_atomically(const std::string& path, const std::string& text);

/// The files a run writes into its folder (and their in-progress names).
const std::vector<std::string>& result_files();

/// Makes `dir` ready for a run before it starts: creates it, checks that a file can be
/// written there, and removes the result files (complete or partial) an earlier run left, so
/// that the folder never mixes two runs. Throws WriteError with what to do.
void prepare_results_folder(const std::string& dir);

}  // namespace scn::io
