#pragma once
// UserError is bad input from the person running forage: a file, a flag or a value. The command
// line prints it as one `forage: error: ...` line and exits with status 2. Anything else thrown
// is a bug in forage.
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace forage {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw UserError(fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace forage
