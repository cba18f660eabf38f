#include "famc/limits.h"

#include <string>

namespace famc {

Status LimitExceededError(std::string_view where, std::string_view what, int64_t limit,
                          std::string_view field) {
  std::string message(where);
  if (!message.empty()) message += ": ";
  message += what;
  message += ", above the limit of " + std::to_string(limit) + " (Limits::";
  message += field;
  message += ")";
  return ResourceExhaustedError(std::move(message));
}

}  // namespace famc
