#pragma once
// Source files and diagnostics: `file:line:col: error|warning: message [code]`, the source
// line, a caret and an optional hint. Positions are byte offsets into a file of a SourceSet.
#include <cstddef>
#include <string>
#include <vector>

namespace scn::dsl {

struct SourceLoc {
  int file = -1;            // index into SourceSet; -1 = no position (command line)
  std::size_t offset = 0;   // byte offset in that file
  bool valid() const { return file >= 0; }
};

struct SourceFile {
  std::string path;     // as given or as resolved for imports
  std::string text;
  std::vector<std::size_t> line_starts;
  SourceLoc imported_at;  // where an `import` brought this file in; invalid for roots
};

class SourceSet {
 public:
  int add(std::string path, std::string text, SourceLoc imported_at = {});
  const SourceFile& file(int index) const { return files_.at(static_cast<std::size_t>(index)); }
  int size() const { return static_cast<int>(files_.size()); }
  // 1-based line and column (columns count bytes).
  std::pair<int, int> line_col(SourceLoc loc) const;
  std::string line_text(SourceLoc loc) const;
  int find(const std::string& path) const;

 private:
  std::vector<SourceFile> files_;
};

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;     // "L01" ... see docs/language.md
  std::string message;
  SourceLoc loc;
  std::string hint;     // e.g. "did you mean 'J1'?"
};

class Diagnostics {
 public:
  void error(std::string code, SourceLoc loc, std::string message, std::string hint = {});
  void warning(std::string code, SourceLoc loc, std::string message, std::string hint = {});
  const std::vector<Diagnostic>& all() const { return items_; }
  std::size_t error_count() const;
  std::size_t warning_count() const;
  // Stable order: by file, offset, then insertion.
  void sort();

 private:
  std::vector<Diagnostic> items_;
};

// Text form with source line, caret, hint and the import chain.
std::string format_text(const SourceSet& sources, const Diagnostic& d);
// One JSON document: {"diagnostics":[{file,line,column,severity,code,message,hint,imported_from}],
// "errors":n,"warnings":n}.
std::string format_json(const SourceSet& sources, const std::vector<Diagnostic>& ds);

// Nearest name by edit distance (for "did you mean"); empty when nothing is close.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace scn::dsl
