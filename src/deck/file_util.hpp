// Writing output files safely: whole files go to a temporary name and are renamed into place.
#pragma once

#include <string>
#include <string_view>

namespace asbal::deck {

// Write `bytes` to path + ".tmp", flush, rename to path. Throws std::runtime_error on failure.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace asbal::deck
