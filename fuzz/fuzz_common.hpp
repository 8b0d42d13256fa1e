#pragma once
// Shared by the libFuzzer targets of fuzz/: an input may be rejected with InputError (the CLI
// prints it as one line and exits 2); any other exception escaping a parser is a bug (the CLI
// would report an internal error, exit 3), so it aborts and libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"

namespace acyclic::fuzz {

template <class F>
void expectOnlyInputErrors(F&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    // Expected: bad input. The message must name something (never empty).
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "fuzz: InputError with an empty message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: unexpected exception (not an InputError): %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: unexpected non-standard exception\n");
    std::abort();
  }
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline void quiet() { setLogLevel(LogLevel::Quiet); }

}  // namespace acyclic::fuzz
