// Stage worldfile tokenizer; character classes follow Stage's worldfile.cc
// (words: alnum and ".-_[]", numbers: "+-.0123456789").
#include "stage_like_sim/world/worldfile_tokenizer.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace stage_like_sim {
namespace {

std::string dirOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string readFile(const std::string& path, const SourceLocation* from) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (from) throw WorldError(*from, "cannot open include file '" + path + "'");
    throw WorldError(path, "cannot open world file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool isWordChar(int c) { return std::isalnum(c) || std::strchr(".-_[]", c) != nullptr; }
bool isNumberChar(int c) { return std::strchr("+-.0123456789", c) != nullptr && c != 0; }

// Offset of the first byte that is not part of valid UTF-8, or npos. A worldfile is text; a binary
// file given by mistake is refused with its line instead of a stray "unexpected character".
size_t firstInvalidUtf8(const std::string& text) {
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || (len == 2 && c < 0xC2) || i + len > n) return i;
    for (size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

void tokenize(const std::string& text, const std::string& file, std::vector<Token>& out,
              std::set<std::string>& open_files) {
  const size_t bad = firstInvalidUtf8(text);
  if (bad != std::string::npos) {
    const int bad_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n'));
    throw WorldError(SourceLocation{file, bad_line}, "bytes that are not UTF-8 text (is this a worldfile?)");
  }
  int line = 1;
  size_t i = 0;
  const size_t n = text.size();
  auto here = [&]() { return SourceLocation{file, line}; };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == '\r' || c == ' ' || c == '\t' || c == '\f' || c == '\v') {
      ++i;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '"') {
      const size_t start = ++i;
      while (i < n && text[i] != '"' && text[i] != '\n') ++i;
      if (i >= n || text[i] != '"') throw WorldError(here(), "unterminated string constant");
      out.push_back({Token::String, text.substr(start, i - start), here()});
      ++i;
    } else if (c == '(' || c == ')' || c == '[' || c == ']') {
      const Token::Type t = c == '(' ? Token::OpenEntity
                            : c == ')' ? Token::CloseEntity
                            : c == '[' ? Token::OpenTuple
                                       : Token::CloseTuple;
      out.push_back({t, std::string(1, c), here()});
      ++i;
    } else if (std::isalpha(static_cast<unsigned char>(c))) {
      const size_t start = i;
      while (i < n && isWordChar(static_cast<unsigned char>(text[i]))) ++i;
      std::string word = text.substr(start, i - start);
      if (word == "include") {
        // `include "file"`: the included tokens replace the statement.
        while (i < n && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i >= n || text[i] != '"') throw WorldError(here(), "syntax error in include statement");
        const size_t s = ++i;
        while (i < n && text[i] != '"' && text[i] != '\n') ++i;
        if (i >= n || text[i] != '"') throw WorldError(here(), "unterminated string constant");
        std::string name = text.substr(s, i - s);
        ++i;
        std::string full = (!name.empty() && name[0] == '/') ? name : dirOf(file) + "/" + name;
        const SourceLocation at = here();
        if (open_files.count(full)) throw WorldError(at, "include loop through '" + full + "'");
        const std::string inc = readFile(full, &at);
        open_files.insert(full);
        tokenize(inc, full, out, open_files);
        open_files.erase(full);
      } else {
        out.push_back({Token::Word, word, here()});
      }
    } else if (isNumberChar(static_cast<unsigned char>(c))) {
      const size_t start = i;
      while (i < n && isNumberChar(static_cast<unsigned char>(text[i]))) ++i;
      // Stage also accepts exponents written with e (strtod does); keep them.
      while (i < n && (text[i] == 'e' || text[i] == 'E') && i + 1 < n &&
             isNumberChar(static_cast<unsigned char>(text[i + 1]))) {
        ++i;
        while (i < n && isNumberChar(static_cast<unsigned char>(text[i]))) ++i;
      }
      out.push_back({Token::Number, text.substr(start, i - start), here()});
    } else {
      throw WorldError(here(), std::string("unexpected character '") + c + "'");
    }
  }
}

}  // namespace

std::vector<Token> tokenizeWorldText(const std::string& text, const std::string& file) {
  std::vector<Token> out;
  std::set<std::string> open{file};
  tokenize(text, file, out, open);
  return out;
}

std::vector<Token> tokenizeWorldfile(const std::string& path) {
  return tokenizeWorldText(readFile(path, nullptr), path);
}

}  // namespace stage_like_sim
