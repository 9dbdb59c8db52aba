#include "rinscal/io/document/document_file.h"

#include <fstream>

namespace rinscal {

const char* read_document(const std::string& filename, std::string& text) {
  std::ifstream in(filename, std::ios::binary | std::ios::ate);
  if (!in) return "cannot open";
  const std::streamoff size = in.tellg();
  if (size < 0) return "cannot read";
  if (static_cast<std::size_t>(size) > kMaxDocumentBytes) return "larger than 16 MB, not a RINScal document";
  text.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(text.data(), size)) return "cannot read";
  return nullptr;
}

}  // namespace rinscal
