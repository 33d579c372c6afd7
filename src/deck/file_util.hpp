// Writing output files safely: whole files go to a temporary name and are renamed into place.
#pragma once

#include <string>
#include <string_view>

namespace asbal::deck {

// Write `bytes` to path + ".tmp", flush, rename to path. Throws std::runtime_error with the reason
// on failure, and leaves neither the temporary file nor a damaged `path`.
void write_file_atomic(const std::string& path, std::string_view bytes);

// An output file that grows by whole records: a record that cannot be written entirely (disk full,
// file size limit) is cut off again, so the file always ends with a whole record, and the error
// names the file and the reason. Unbuffered: what append() returned from is in the file.
class AppendFile {
 public:
  explicit AppendFile(std::string path);  // created or truncated
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(std::string_view record);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  long long size_ = 0;  // of the whole records written
};

}  // namespace asbal::deck
