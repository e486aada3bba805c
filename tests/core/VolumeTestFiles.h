#pragma once
// Writing small volume files for the reader tests.

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace shapetf::test {

void writeBytes(const std::string& path, const std::string& bytes);
void writeGzip(const std::string& path, const std::string& bytes);

/// The bytes of `values`, in little or big endian order.
template <typename T> std::string bytesOf(const std::vector<T>& values, bool bigEndian = false) {
  std::string out(values.size() * sizeof(T), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &values[i], sizeof(T));
    if (bigEndian) std::reverse(b, b + sizeof(T)); // the test machines are little-endian
    std::memcpy(&out[i * sizeof(T)], b, sizeof(T));
  }
  return out;
}

/// values[i] = f(i) for i < n.
template <typename T, typename F> std::vector<T> ramp(std::size_t n, F f) {
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(f(i));
  return v;
}

} // namespace shapetf::test
