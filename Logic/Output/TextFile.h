#pragma once
// Text outputs written whole or not at all.
#include <string>

namespace fc {

// Writes text to a temporary file beside path and renames it into place; on
// failure throws InputError naming path and leaves an existing file untouched.
void WriteTextFile(const std::string& text, const std::string& path);

} // namespace fc
