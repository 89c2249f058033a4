#include "core/io/KeywordDeck.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.hpp"

namespace shrike {

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper((unsigned char)c));
  return s;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace((unsigned char)s[a])) ++a;
  while (b > a && std::isspace((unsigned char)s[b - 1])) --b;
  return s.substr(a, b - a);
}

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

[[noreturn]] void failAt(const std::string& file, int line, const std::string& what) {
  throw InputError(at(file, line) + ": " + what);
}

// A number as LS-DYNA writes it: Fortran's D exponent is taken as E; the whole text must be
// read.
bool parseReal(const std::string& text, double& v) {
  std::string t = text;
  for (auto& c : t)
    if (c == 'd' || c == 'D') c = 'e';
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

bool parseInteger(const std::string& text, long long& v) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtoll(text.c_str(), &end, 10);
  return end && *end == '\0' && errno != ERANGE;
}

struct Reader {
  Deck deck;
  bool longDefault = false;
  std::vector<std::string> stack;  // the files being read, for circular *INCLUDE

  void read(const std::string& file, const std::string& from, int fromLine) {
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(file, ec);
    const std::string key = ec ? file : canon.string();
    if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
      std::string chain;
      for (const auto& f : stack) chain += f + " -> ";
      failAt(from, fromLine, "*INCLUDE: circular inclusion: " + chain + key);
    }
    std::ifstream in(file, std::ios::binary);
    if (std::filesystem::is_directory(file, ec)) {
      if (from.empty()) throw InputError("keyword deck '" + file + "': is a directory");
      failAt(from, fromLine, "*INCLUDE: '" + file + "' is a directory");
    }
    if (!in) {
      const std::string why = std::strerror(errno);
      if (from.empty()) throw InputError("keyword deck '" + file + "': cannot open it: " + why);
      failAt(from, fromLine, "*INCLUDE: cannot open '" + file + "': " + why);
    }
    stack.push_back(key);
    deck.files.push_back(file);
    std::string text;
    int n = 0;
    DeckKeyword* current = nullptr;
    int empty = 0;  // an empty line after a card of the current keyword
    while (std::getline(in, text)) {
      ++n;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.find('\0') != std::string::npos)
        failAt(file, n, "a NUL byte: this is not a text keyword deck");
      if (text.empty() && current && !current->cards.empty() && empty == 0) empty = n;
      if (text.empty() || text[0] == '$') continue;
      if (text[0] == '*') {
        DeckKeyword k = keywordLine(text, file, n);
        empty = 0;
        if (k.name == "END") break;
        deck.keywords.push_back(std::move(k));
        current = &deck.keywords.back();
        continue;
      }
      if (!current) {
        if (trim(text).empty()) continue;
        failAt(file, n, "a data line before the first keyword (keyword lines start with '*')");
      }
      // An empty line between two cards is skipped: say so, since a card of defaults may have
      // been meant (that is a line of spaces).
      if (empty > 0)
        deck.warnings.push_back(at(file, empty) + ": an empty line inside *" + current->name +
                                " was skipped (a card of default values is a line of spaces)");
      empty = 0;
      current->cards.push_back({text, file, n});
    }
    // What this file defined and included: *TITLE, *PARAMETER, *INCLUDE are handled here, in
    // order, so that an included file sees the parameters defined before it.
    stack.pop_back();
  }

  DeckKeyword keywordLine(const std::string& text, const std::string& file, int line) {
    DeckKeyword k;
    k.file = file, k.line = line;
    size_t i = 1;
    while (i < text.size() && !std::isspace((unsigned char)text[i]) && text[i] != '+' &&
           text[i] != '%')
      ++i;
    k.name = upper(text.substr(1, i - 1));
    if (k.name.empty()) failAt(file, line, "a '*' without a keyword name");
    std::string rest = trim(text.substr(i));
    k.longFormat = longDefault;
    if (k.name == "KEYWORD") {
      std::istringstream opts(rest);
      for (std::string o; opts >> o;) {
        const std::string u = upper(o);
        if (u == "LONG=Y" || u == "LONG=YES")
          longDefault = true;
        else if (u == "LONG=S" || u == "LONG=N" || u == "LONG=NO")
          longDefault = false;
        else if (u.rfind("LONG=", 0) == 0)
          failAt(file, line,
                 "*KEYWORD: option '" + o + "' is not supported: valid are long=y, long=s");
        // A memory size (a number, or memory=...) means nothing here.
      }
      return k;
    }
    if (rest == "+")
      k.longFormat = true;
    else if (rest == "-")
      k.longFormat = false;
    else if (rest == "%")
      failAt(file, line,
             "*" + k.name +
                 " %: the I10 (%) format is not supported; use the standard "
                 "or the long (+) format");
    else if (!rest.empty() && rest[0] != '$')
      failAt(file, line,
             "*" + k.name + ": unexpected text '" + rest +
                 "' after the keyword (only '+' or '-' may follow it)");
    return k;
  }
};

// *TITLE, *PARAMETER and *INCLUDE, in reading order; *INCLUDE's files are read at its place.
void expand(Reader& r, std::vector<DeckKeyword>& out, std::vector<DeckKeyword> in, int depth);

std::vector<DeckKeyword> readFile(Reader& r, const std::string& file, const std::string& from,
                                  int fromLine) {
  r.deck.keywords.clear();
  r.read(file, from, fromLine);
  return std::move(r.deck.keywords);
}

void parameters(Reader& r, const DeckKeyword& k) {
  for (size_t c = 0; c < k.cards.size(); ++c) {
    const DeckLine& l = k.cards[c];
    std::vector<std::string> items;
    if (l.text.find(',') != std::string::npos) {
      std::string item;
      std::istringstream s(l.text);
      while (std::getline(s, item, ',')) items.push_back(item);
    } else {
      const int w = k.longFormat ? 20 : 10;
      for (size_t a = 0; a < l.text.size(); a += size_t(w))
        items.push_back(l.text.substr(a, size_t(w)));
    }
    for (size_t a = 0; a < items.size(); a += 2) {
      const std::string spec = trim(items[a]);
      if (spec.empty()) continue;
      const std::string value = a + 1 < items.size() ? trim(items[a + 1]) : "";
      const char type = char(std::toupper((unsigned char)spec[0]));
      const std::string name = upper(trim(spec.substr(1)));
      const std::string where = at(l.file, l.line) + ": *PARAMETER";
      if ((type != 'R' && type != 'I' && type != 'C') || name.empty())
        throw InputError(where + ": '" + spec +
                         "' is not a parameter: write its type (R, I or C) then its name, e.g. "
                         "'R rho'");
      if (r.deck.numbers.count(name) || r.deck.texts.count(name))
        throw InputError(where + ": parameter '" + name + "' is defined twice");
      if (type == 'C') {
        r.deck.texts[name] = value;
        continue;
      }
      double v = 0;
      long long iv = 0;
      if (type == 'R' ? !parseReal(value, v) : !parseInteger(value, iv))
        throw InputError(where + ": parameter '" + name + "' = '" + value + "' is not " +
                         (type == 'R' ? "a number" : "an integer"));
      r.deck.numbers[name] = type == 'R' ? v : double(iv);
    }
  }
}

void expand(Reader& r, std::vector<DeckKeyword>& out, std::vector<DeckKeyword> in, int depth) {
  for (auto& k : in) {
    if (k.name == "TITLE") {
      if (!k.cards.empty()) r.deck.title = trim(k.cards[0].text);
      continue;
    }
    if (k.name == "PARAMETER") {
      parameters(r, k);
      continue;
    }
    if (k.name.rfind("PARAMETER_", 0) == 0)
      failAt(k.file, k.line,
             "*" + k.name +
                 " is not supported: only *PARAMETER (R, I and C "
                 "values) is");
    if (k.name == "INCLUDE") {
      for (const auto& l : k.cards) {
        const std::string name = trim(l.text);
        if (name.empty()) continue;
        std::filesystem::path p(name);
        if (p.is_relative()) p = std::filesystem::path(l.file).parent_path() / p;
        r.stack.push_back(std::filesystem::weakly_canonical(k.file).string());
        std::vector<DeckKeyword> sub = readFile(r, p.string(), l.file, l.line);
        expand(r, out, std::move(sub), depth + 1);
        r.stack.pop_back();
      }
      continue;
    }
    if (k.name.rfind("INCLUDE_", 0) == 0)
      failAt(k.file, k.line, "*" + k.name + " is not supported: use *INCLUDE with the file's path");
    out.push_back(std::move(k));
  }
}

}  // namespace

std::string DeckKeyword::where() const {
  return at(file, line) + ": *" + name;
}

Deck readKeywordDeck(const std::string& file) {
  Reader r;
  std::vector<DeckKeyword> top = readFile(r, file, "", 0);
  std::vector<DeckKeyword> all;
  expand(r, all, std::move(top), 0);
  r.deck.keywords = std::move(all);
  return std::move(r.deck);
}

DeckCard::DeckCard(const Deck& deck, const DeckKeyword& keyword, size_t card,
                   std::vector<int> widths, std::vector<std::string> names)
    : deck_(deck), keyword_(keyword), card_(card), names_(std::move(names)) {
  if (card >= keyword.cards.size())
    throw InputError(keyword.where() + ": card " + std::to_string(card + 1) +
                     " is missing (the keyword has " + std::to_string(keyword.cards.size()) +
                     " card(s))");
  const DeckLine& l = keyword.cards[card];
  if (l.text.find('\t') != std::string::npos)
    throw InputError(at(l.file, l.line) + ": *" + keyword.name + ", card " +
                     std::to_string(card + 1) +
                     ": a tab character; write fields with spaces "
                     "(fixed columns) or commas (free format)");
  if (l.text.find(',') != std::string::npos) {
    std::string item;
    std::istringstream s(l.text);
    while (std::getline(s, item, ',')) fields_.push_back(item);
    if (!l.text.empty() && l.text.back() == ',') fields_.push_back("");
    if (fields_.size() > widths.size()) {
      // Trailing empty items (a comma at the end) are harmless.
      while (fields_.size() > widths.size() && trim(fields_.back()).empty()) fields_.pop_back();
      if (fields_.size() > widths.size())
        throw InputError(at(l.file, l.line) + ": *" + keyword.name + ", card " +
                         std::to_string(card + 1) + ": " + std::to_string(fields_.size()) +
                         " comma-separated fields, the card has " + std::to_string(widths.size()));
    }
    fields_.resize(widths.size());
    columns_.assign(widths.size(), {0, 0});
    return;
  }
  size_t c = 0;
  for (int w : widths) {
    const size_t width = size_t(keyword.longFormat ? 20 : w);
    fields_.push_back(c < l.text.size() ? l.text.substr(c, width) : "");
    columns_.emplace_back(int(c) + 1, int(c + width));
    c += width;
  }
  if (l.text.size() > c && !trim(l.text.substr(c)).empty())
    throw InputError(at(l.file, l.line) + ": *" + keyword.name + ", card " +
                     std::to_string(card + 1) + ": text '" + trim(l.text.substr(c)) +
                     "' beyond column " + std::to_string(c) + ", where the card's " +
                     std::to_string(widths.size()) +
                     " field(s) end (a field in the wrong "
                     "columns?)");
}

std::string DeckCard::where(int i) const {
  const DeckLine& l = keyword_.cards[card_];
  std::string s = at(l.file, l.line) + ": *" + keyword_.name + ", card " +
                  std::to_string(card_ + 1) + ", field ";
  s += size_t(i) < names_.size() ? "'" + names_[size_t(i)] + "'" : std::to_string(i + 1);
  if (size_t(i) < columns_.size() && columns_[size_t(i)].first > 0)
    s += " (columns " + std::to_string(columns_[size_t(i)].first) + "-" +
         std::to_string(columns_[size_t(i)].second) + ")";
  else
    s += " (item " + std::to_string(i + 1) + ")";
  return s;
}

void DeckCard::fail(int i, const std::string& what) const {
  throw InputError(where(i) + ": " + what);
}

bool DeckCard::blank(int i) const {
  return i < 0 || i >= size() || trim(fields_[size_t(i)]).empty();
}

std::string DeckCard::resolve(int i) const {
  std::string t = trim(fields_[size_t(i)]);
  const bool negative = t.size() > 1 && t[0] == '-' && t[1] == '&';
  if (negative) t = t.substr(1);
  if (t.empty() || t[0] != '&') return negative ? "-" + t : t;
  const std::string name = upper(t.substr(1));
  const auto n = deck_.numbers.find(name);
  if (n != deck_.numbers.end()) {
    std::ostringstream s;
    s.precision(17);
    s << (negative ? -n->second : n->second);
    return s.str();
  }
  const auto c = deck_.texts.find(name);
  if (c != deck_.texts.end() && !negative) return c->second;
  std::vector<std::string> known;
  for (const auto& [k, v] : deck_.numbers) known.push_back(k);
  for (const auto& [k, v] : deck_.texts) known.push_back(k);
  std::string msg = "'" + t + "' names no *PARAMETER";
  const std::string close = closestMatch(name, known);
  if (!close.empty()) msg += ". Did you mean '&" + close + "'?";
  fail(i, msg);
}

double DeckCard::real(int i, double def) const {
  if (blank(i)) return def;
  const std::string t = resolve(i);
  double v = 0;
  if (!parseReal(t, v)) fail(i, "'" + t + "' is not a number");
  return v;
}

long long DeckCard::integer(int i, long long def) const {
  if (blank(i)) return def;
  const std::string t = resolve(i);
  long long v = 0;
  if (!parseInteger(t, v)) {
    double d = 0;
    // A whole number written as a real (LS-DYNA reads some integer fields as reals).
    if (parseReal(t, d) && d == std::floor(d) && std::fabs(d) < 9e15) return (long long)d;
    fail(i, "'" + t + "' is not an integer");
  }
  return v;
}

std::string DeckCard::text(int i) const {
  if (blank(i)) return "";
  return resolve(i);
}

}  // namespace shrike
