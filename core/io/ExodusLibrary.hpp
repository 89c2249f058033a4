// What the Exodus files' readers and writers share about the Exodus 6.02 C library: its last
// error message, quiet error handling, name buffers and a handle that closes itself. Internal to
// core/io/Exodus*.cpp (the rest of the code sees core/io/Exodus.hpp only).
#pragma once

#include <exodusII.h>
#include <netcdf.h>

#include <cctype>
#include <string>

namespace shrike::exodus {

// Room for any name the library can return: we never raise its read length beyond NC_MAX_NAME.
constexpr size_t kNameBuffer = NC_MAX_NAME + 2;

// The library keeps its last message for ex_get_err even with EX_VERBOSE off.
inline std::string libraryMessage() {
  const char* msg = nullptr;
  const char* func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  std::string s = (msg && *msg) ? msg : "unknown Exodus error";
  // Codes between the Exodus-specific ones are netCDF errors or errno values.
  if (code != 0 && code > -1000 && code < 1000) {
    const std::string detail = nc_strerror(code);
    if (detail != "Unknown Error") s += " (" + detail + ")";
  }
  return s;
}

// Library messages go to ex_get_err only; EX_ABORT stays off so a bad file cannot exit() us.
inline void quietLibrary() {
  ex_opts(EX_DEFAULT);
}

inline std::string trimmed(const char* s) {
  std::string r(s);
  while (!r.empty() && (std::isspace((unsigned char)r.back()) || r.back() == '\0')) r.pop_back();
  size_t b = 0;
  while (b < r.size() && std::isspace((unsigned char)r[b])) ++b;
  return r.substr(b);
}

inline std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper((unsigned char)c));
  return s;
}

class FileCloser {
 public:
  explicit FileCloser(int id) : id_(id) {}
  ~FileCloser() {
    if (id_ >= 0) ex_close(id_);
  }
  int release() {
    const int id = id_;
    id_ = -1;
    return id;
  }
  FileCloser(const FileCloser&) = delete;
  FileCloser& operator=(const FileCloser&) = delete;

 private:
  int id_;
};

}  // namespace shrike::exodus
