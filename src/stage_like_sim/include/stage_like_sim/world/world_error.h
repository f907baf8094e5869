// Errors raised while loading a world: they carry "file:line: problem" so the
// user can fix the world file (bad worlds are refused with a location).
#pragma once

#include <stdexcept>
#include <string>

namespace stage_like_sim {

struct SourceLocation {
  std::string file;
  int line = 0;
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

class WorldError : public std::runtime_error {
 public:
  WorldError(const SourceLocation& where, const std::string& problem)
      : std::runtime_error(where.str() + ": " + problem), where_(where), problem_(problem) {}
  WorldError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), where_{file, 0}, problem_(problem) {}
  const SourceLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

}  // namespace stage_like_sim
