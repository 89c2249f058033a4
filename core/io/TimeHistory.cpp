#include "core/io/TimeHistory.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace shrike {

std::vector<std::string> TimeHistory::baseColumns() {
  return {"time",
          "dt",
          "step",
          "kinetic_energy",
          "internal_energy",
          "hourglass_energy",
          "contact_energy",
          "total_energy",
          "momentum_x",
          "momentum_y",
          "momentum_z",
          "mass",
          "particles"};
}

TimeHistory::TimeHistory(const std::string& file, const std::vector<std::string>& extra,
                         bool append)
    : file_(file), numExtra_(extra.size()) {
  f_ = std::fopen(file.c_str(), append ? "a" : "w");
  if (!f_)
    throw RunError("cannot open the time history '" + file +
                   "' for writing: " + std::strerror(errno));
  if (!append) {
    std::string header;
    for (const auto& c : baseColumns()) header += (header.empty() ? "" : ",") + c;
    for (const auto& c : extra) header += "," + c;
    if (std::fprintf(f_, "%s\n", header.c_str()) < 0 || std::fflush(f_) != 0) {
      const std::string why = std::strerror(errno);
      std::fclose(f_);
      f_ = nullptr;
      throw RunError("writing the time history '" + file + "' failed: " + why);
    }
  }
}

void TimeHistory::truncateAfter(const std::string& file, long long step,
                                const std::vector<std::string>& extra) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return;
  std::ifstream in(file);
  if (!in) throw RunError("restart: cannot read the time history '" + file + "'");
  std::string header, line;
  std::getline(in, header);
  std::string expected;
  for (const auto& c : baseColumns()) expected += (expected.empty() ? "" : ",") + c;
  for (const auto& c : extra) expected += "," + c;
  if (header != expected)
    throw RunError("restart: the time history '" + file +
                   "' has other columns than this run writes (another model?): '" + header + "'");
  // Rows up to `step` (the third column), a row cut short by the interruption dropped.
  std::ostringstream kept;
  kept << header << "\n";
  while (std::getline(in, line)) {
    const size_t a = line.find(','), b = a == std::string::npos ? a : line.find(',', a + 1);
    if (b == std::string::npos || in.eof()) break;
    const size_t c = line.find(',', b + 1);
    if (c == std::string::npos) break;
    if (std::stoll(line.substr(b + 1, c - b - 1)) > step) break;
    kept << line << "\n";
  }
  in.close();
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << kept.str();
    if (!out.flush()) throw RunError("restart: cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw RunError("restart: cannot replace the time history '" + file + "': " + ec.message());
}

TimeHistory::~TimeHistory() {
  if (f_) std::fclose(f_);
}

void TimeHistory::write(const TimeState& t, const GlobalSums& s) {
  if (!f_) throw RunError("the time history '" + file_ + "' is not open");
  // 17 significant digits: every value reads back as the same double (runs compared bit for
  // bit, theory.md §6.4).
  int n = std::fprintf(
      f_, "%.17g,%.17g,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld", t.time,
      t.dt, t.step, s.kinetic, s.internal, s.hourglass, s.contact, s.total(), s.momentum[0],
      s.momentum[1], s.momentum[2], s.mass, s.particles);
  bool ok = n >= 0;
  for (size_t k = 0; k < numExtra_; ++k)
    ok = std::fprintf(f_, ",%.17g", k < s.extra.size() ? s.extra[k].second : 0.0) >= 0 && ok;
  ok = std::fprintf(f_, "\n") >= 0 && ok;
  if (!ok || std::fflush(f_) != 0)
    throw RunError("writing the time history '" + file_ + "' failed: " + std::strerror(errno));
}

}  // namespace shrike
