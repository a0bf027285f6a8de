#include "stereotrack/util/natural_sort.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace stereotrack {
namespace {

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      // Compare the digit runs by value: skip leading zeros, then by length, then lexically.
      size_t i_end = i;
      size_t j_end = j;
      while (i_end < a.size() && IsDigit(a[i_end])) ++i_end;
      while (j_end < b.size() && IsDigit(b[j_end])) ++j_end;
      size_t i_nz = i;
      size_t j_nz = j;
      while (i_nz + 1 < i_end && a[i_nz] == '0') ++i_nz;
      while (j_nz + 1 < j_end && b[j_nz] == '0') ++j_nz;
      const size_t a_len = i_end - i_nz;
      const size_t b_len = j_end - j_nz;
      if (a_len != b_len) return a_len < b_len;
      const int cmp = a.compare(i_nz, a_len, b, j_nz, b_len);
      if (cmp != 0) return cmp < 0;
      // Equal values: fewer leading zeros first, so the order is total.
      if (i_end - i != j_end - j) return i_end - i < j_end - j;
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

void NaturalSort(std::vector<std::string>* names) {
  std::sort(names->begin(), names->end(), NaturalLess);
}

std::optional<long long> NumberInFileName(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  size_t end = stem.size();
  while (end > 0 && !IsDigit(stem[end - 1])) --end;
  if (end == 0) return std::nullopt;
  size_t begin = end;
  while (begin > 0 && IsDigit(stem[begin - 1])) --begin;
  // Cap the length so a long digit run cannot overflow.
  begin = std::max(begin, end > 18 ? end - 18 : size_t{0});
  return std::stoll(stem.substr(begin, end - begin));
}

}  // namespace stereotrack
