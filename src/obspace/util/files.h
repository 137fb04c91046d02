// Small file helpers shared by the executors and the search stage.
#pragma once

#include <string>

namespace obspace {

// The whole file as text ("" when it cannot be read).
std::string ReadTextFile(const std::string& path);

// Writes `text` to path.tmp, then renames it over `path`: a reader sees the
// old or the new file, never half of one. Throws std::runtime_error naming
// the path when the file cannot be written.
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace obspace
