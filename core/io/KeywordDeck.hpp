// LS-DYNA keyword decks, the format only (issue 19 §1): *KEYWORD ... *END, '$' comments,
// *TITLE, *INCLUDE (paths relative to the including file, circular inclusion refused),
// *PARAMETER with &name references, fixed columns or free format with commas, long format
// ('+' after a keyword, or *KEYWORD long=y). The deck is read into its keywords and their
// cards, each card with its file and line, and a card's fields are read by DeckCard against
// the column widths its keyword defines. What a keyword means is the importer's business; every
// problem here is an InputError naming the file, the line, the keyword and the field.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace shrike {

struct DeckLine {
  std::string text;  // the line as written (no line end)
  std::string file;
  int line = 0;
};

struct DeckKeyword {
  std::string name;  // upper case, without '*' and the format suffix: "MAT_ELASTIC_TITLE"
  std::string file;
  int line = 0;
  bool longFormat = false;      // every field 20 columns wide
  std::vector<DeckLine> cards;  // the data lines, comments left out
  // "deck.k:12: *MAT_ELASTIC"
  std::string where() const;
};

struct Deck {
  std::string title;                         // *TITLE's card
  std::vector<DeckKeyword> keywords;         // in reading order, *INCLUDE expanded
  std::map<std::string, double> numbers;     // *PARAMETER R and I values, by upper-case name
  std::map<std::string, std::string> texts;  // *PARAMETER C values
  std::vector<std::string> files;            // the files read, the main one first
  // "deck.k:12: an empty line inside *NODE was skipped ..." (between two cards of a keyword)
  std::vector<std::string> warnings;
};

// Reads `file` and everything it includes.
Deck readKeywordDeck(const std::string& file);

// The fields of card `card` of a keyword. `widths`: the columns of each field in the standard
// format (the long format makes each 20); `names`: the fields' names, for messages. A card
// holding a comma is free format: its fields are the comma-separated items in order.
class DeckCard {
 public:
  DeckCard(const Deck& deck, const DeckKeyword& keyword, size_t card, std::vector<int> widths,
           std::vector<std::string> names);
  int size() const { return int(fields_.size()); }
  bool blank(int i) const;
  // A blank field gives `def`; an &name reference its *PARAMETER value (-&name its negative).
  double real(int i, double def) const;
  long long integer(int i, long long def) const;
  std::string text(int i) const;  // trimmed
  // "deck.k:14: *MAT_ELASTIC, card 1, field 'RO' (columns 11-20)"
  std::string where(int i) const;
  [[noreturn]] void fail(int i, const std::string& what) const;

 private:
  std::string resolve(int i) const;  // the field's text, &references replaced
  const Deck& deck_;
  const DeckKeyword& keyword_;
  size_t card_;
  std::vector<std::string> names_;
  std::vector<std::string> fields_;
  std::vector<std::pair<int, int>> columns_;  // 1-based first and last column (0, 0: free)
};

}  // namespace shrike
