#include "scn/dsl/diagnostics.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "scn/dsl/text.hpp"

namespace scn::dsl {

int SourceSet::add(std::string path, std::string text, SourceLoc imported_at) {
  SourceFile f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.imported_at = imported_at;
  f.line_starts.push_back(0);
  // A line ends at LF, CRLF or a lone CR (old Mac files).
  for (std::size_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n' || (f.text[i] == '\r' && (i + 1 == f.text.size() || f.text[i + 1] != '\n')))
      f.line_starts.push_back(i + 1);
  files_.push_back(std::move(f));
  return static_cast<int>(files_.size()) - 1;
}

std::pair<int, int> SourceSet::line_col(SourceLoc loc) const {
  if (!loc.valid()) return {0, 0};
  const auto& starts = file(loc.file).line_starts;
  const auto it = std::upper_bound(starts.begin(), starts.end(), loc.offset);
  const auto line = static_cast<int>(it - starts.begin());
  const std::size_t begin = starts[static_cast<std::size_t>(line - 1)];
  const std::string_view text = file(loc.file).text;
  const std::size_t offset = std::min(loc.offset, text.size());
  const auto col = static_cast<int>(utf8_length(text.substr(begin, offset - begin))) + 1;
  return {line, col};
}

std::string SourceSet::line_text(SourceLoc loc) const {
  if (!loc.valid()) return {};
  const auto& f = file(loc.file);
  const auto [line, col] = line_col(loc);
  const std::size_t begin = f.line_starts[static_cast<std::size_t>(line - 1)];
  std::size_t end = f.text.find_first_of("\r\n", begin);
  if (end == std::string::npos) end = f.text.size();
  return f.text.substr(begin, end - begin);
}

int SourceSet::find(const std::string& path) const {
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (files_[i].path == path) return static_cast<int>(i);
  return -1;
}

void Diagnostics::error(std::string code, SourceLoc loc, std::string message, std::string hint) {
  items_.push_back({Severity::error, std::move(code), std::move(message), loc, std::move(hint)});
}
void Diagnostics::warning(std::string code, SourceLoc loc, std::string message,
                          std::string hint) {
  items_.push_back({Severity::warning, std::move(code), std::move(message), loc, std::move(hint)});
}
std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}
std::size_t Diagnostics::warning_count() const {
  return static_cast<std::size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::warning;
  }));
}
void Diagnostics::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.loc.file != b.loc.file) return a.loc.file < b.loc.file;
    return a.loc.offset < b.loc.offset;
  });
}

namespace {
const char* severity_name(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: break;
  }
  return "note";
}
}  // namespace

std::string format_text(const SourceSet& sources, const Diagnostic& d) {
  std::string out;
  if (d.loc.valid()) {
    const auto [line, col] = sources.line_col(d.loc);
    out += valid_utf8(sources.file(d.loc.file).path) + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  } else {
    out += "scn: ";
  }
  out += std::string(severity_name(d.severity)) + ": " + valid_utf8(d.message) + " [" + d.code + "]\n";
  if (d.loc.valid()) {
    // The source line in code points (a caret never splits a character); a long line is
    // shown as a window around the column.
    const std::string line = valid_utf8(sources.line_text(d.loc));
    const auto col = static_cast<std::size_t>(sources.line_col(d.loc).second);
    std::vector<std::string_view> chars;
    for (std::size_t i = 0; i < line.size();) {
      const std::size_t n = std::max<std::size_t>(1, utf8_sequence(line, i));
      chars.push_back(std::string_view(line).substr(i, n));
      i += n;
    }
    constexpr std::size_t kWindow = 120;
    std::size_t first = 0;
    if (chars.size() > kWindow && col > kWindow / 2) first = std::min(col - kWindow / 2, chars.size() - kWindow / 2);
    const std::size_t last = std::min(chars.size(), first + kWindow);
    std::string shown, caret;
    if (first > 0) {
      shown += "...";
      caret += "   ";
    }
    for (std::size_t i = first; i < last; ++i) {
      shown += chars[i];
      // Keep tabs so the caret lines up under the source.
      if (i + 1 < col) caret += chars[i] == "\t" ? '\t' : ' ';
    }
    if (last < chars.size()) shown += "...";
    out += "  " + shown + "\n  " + caret + "^\n";
  }
  if (!d.hint.empty()) out += "  hint: " + valid_utf8(d.hint) + "\n";
  // The import chain, innermost first.
  for (SourceLoc at = d.loc.valid() ? sources.file(d.loc.file).imported_at : SourceLoc{};
       at.valid(); at = sources.file(at.file).imported_at) {
    const auto [line, col] = sources.line_col(at);
    out += "  note: imported from " + valid_utf8(sources.file(at.file).path) + ":" + std::to_string(line) +
           ":" + std::to_string(col) + "\n";
  }
  return out;
}

std::string format_json(const SourceSet& sources, const std::vector<Diagnostic>& ds) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::size_t errors = 0, warnings = 0;
  for (const auto& d : ds) {
    nlohmann::ordered_json j;
    const auto [line, col] = sources.line_col(d.loc);
    j["file"] = d.loc.valid() ? sources.file(d.loc.file).path : std::string();
    j["line"] = line;
    j["column"] = col;
    j["severity"] = severity_name(d.severity);
    j["code"] = d.code;
    j["message"] = d.message;
    if (!d.hint.empty()) j["hint"] = d.hint;
    nlohmann::ordered_json chain = nlohmann::ordered_json::array();
    for (SourceLoc at = d.loc.valid() ? sources.file(d.loc.file).imported_at : SourceLoc{};
         at.valid(); at = sources.file(at.file).imported_at) {
      const auto [l, c] = sources.line_col(at);
      chain.push_back({{"file", sources.file(at.file).path}, {"line", l}, {"column", c}});
    }
    if (!chain.empty()) j["imported_from"] = chain;
    list.push_back(j);
    (d.severity == Severity::error ? errors : warnings) += d.severity == Severity::note ? 0 : 1;
  }
  nlohmann::ordered_json root;
  root["diagnostics"] = list;
  root["errors"] = errors;
  root["warnings"] = warnings;
  return json_text(root) + "\n";
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  // Levenshtein distance where a case change counts as an edit (MN and mn are different
  // units); accept up to about a third of the word length.
  std::string best;
  std::size_t best_d = std::max<std::size_t>(1, (word.size() + 2) / 3) + 1;
  std::size_t best_score = 2 * best_d;
  for (const auto& cand : candidates) {
    if (cand == word) continue;
    // Optimal string alignment: a swap of two neighbours ("tpi" for "tip") is one edit.
    std::vector<std::size_t> before(cand.size() + 1), prev(cand.size() + 1), cur(cand.size() + 1);
    for (std::size_t j = 0; j <= cand.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= cand.size(); ++j) {
        const std::size_t sub = prev[j - 1] + (word[i - 1] == cand[j - 1] ? 0 : 1);
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        if (i > 1 && j > 1 && word[i - 1] == cand[j - 2] && word[i - 2] == cand[j - 1])
          cur[j] = std::min(cur[j], before[j - 2] + 1);
      }
      before = prev;
      std::swap(prev, cur);
    }
    // On a tie prefer a candidate that only adds letters (a dropped letter is the usual typo).
    std::size_t k = 0;
    for (std::size_t j = 0; j < cand.size() && k < word.size(); ++j)
      if (cand[j] == word[k]) ++k;
    const std::size_t score = 2 * prev[cand.size()] - (k == word.size() ? 1 : 0);
    if (score < 2 * best_d) {
      best_d = (score + 1) / 2;
      best_score = score;
      best = cand;
    } else if (score < best_score) {
      best_score = score;
      best = cand;
    }
  }
  return best;
}

}  // namespace scn::dsl
