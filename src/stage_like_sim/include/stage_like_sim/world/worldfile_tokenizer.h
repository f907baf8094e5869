// Tokenizer for Stage worldfiles (the syntax of Stage's worldfile.cc):
// '#' comments, words, numbers, "strings", ( ) for entities, [ ] for tuples,
// and `include "file"` expanded in place, relative to the including file.
#pragma once

#include <string>
#include <vector>

#include "stage_like_sim/world/world_error.h"

namespace stage_like_sim {

struct Token {
  enum Type { Word, Number, String, OpenEntity, CloseEntity, OpenTuple, CloseTuple };
  Type type;
  std::string text;  // without quotes for String
  SourceLocation where;
};

// Reads `path` and every file it includes (recursively). Throws WorldError on
// unreadable files, include loops, unterminated strings and stray characters.
std::vector<Token> tokenizeWorldfile(const std::string& path);

// Tokenizes text already in memory; `file` is used for locations and as the
// base directory of includes.
std::vector<Token> tokenizeWorldText(const std::string& text, const std::string& file);

}  // namespace stage_like_sim
