#pragma once
// Loading the small text documents of RINScal (JSON paths, scenarios,
// parameter sets, limits; the compensation file) in one way: the whole file,
// bounded in size so a wrong or hostile file is refused, not read into memory,
// and every error prefixed with the file name.

#include <cstddef>
#include <string>

namespace rinscal {

inline constexpr std::size_t kMaxDocumentBytes = std::size_t{16} << 20;

// Reads `filename` into `text`; nullptr on success, else why not
// ("cannot open", "larger than 16 MB, not a RINScal document").
const char* read_document(const std::string& filename, std::string& text);

// parse(text) for the file's content; errors of type E (a std::runtime_error)
// come back as E("FILE: message").
template <class E, class Parse>
auto load_document(const std::string& filename, Parse&& parse) {
  std::string text;
  if (const char* why = read_document(filename, text)) throw E(filename + ": " + why);
  try {
    return parse(text);
  } catch (const E& e) {
    throw E(filename + ": " + e.what());
  }
}

}  // namespace rinscal
