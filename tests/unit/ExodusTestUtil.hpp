// Reading values back from a run's Exodus results in the tests.
#pragma once

#include <gtest/gtest.h>

#include <exodusII.h>

#include <string>
#include <vector>

namespace shrike::verification {

// The element variables `wanted` of the first element of block `block` (its Exodus id) in the
// last frame of `file`; a variable the file lacks fails the test and reads as -1.
inline std::vector<double> lastFrameElementValues(const std::string& file,
                                                  const std::vector<std::string>& wanted,
                                                  int block = 1) {
  std::vector<double> out(wanted.size(), -1.0);
  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(file.c_str(), EX_READ, &cpu, &io, &version);
  EXPECT_GE(id, 0) << file;
  if (id < 0) return out;
  const int steps = int(ex_inquire_int(id, EX_INQ_TIME));
  int nv = 0;
  ex_get_variable_param(id, EX_ELEM_BLOCK, &nv);
  std::vector<std::vector<char>> buf(size_t(nv), std::vector<char>(MAX_NAME_LENGTH + 1, '\0'));
  std::vector<char*> names;
  for (auto& b : buf) names.push_back(b.data());
  if (nv > 0) ex_get_variable_names(id, EX_ELEM_BLOCK, nv, names.data());
  for (size_t w = 0; w < wanted.size(); ++w) {
    int index = -1;
    for (int v = 0; v < nv; ++v)
      if (std::string(names[size_t(v)]) == wanted[w]) index = v + 1;
    EXPECT_GT(index, 0) << "no element variable " << wanted[w] << " in " << file;
    if (index > 0) ex_get_var(id, steps, EX_ELEM_BLOCK, index, block, 1, &out[w]);
  }
  ex_close(id);
  return out;
}

}  // namespace shrike::verification
