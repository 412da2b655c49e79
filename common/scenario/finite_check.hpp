// Reports every NaN or infinite floating-point field of a message, anywhere in its tree.
#pragma once

#include <string>

#include "scenario/scenario_error.hpp"

namespace google::protobuf {
class Message;
}

namespace despin::scenario {

// Adds "file: prefix.path = nan unit: must be a finite number" for each non-finite double or
// float (singular or repeated, in any sub-message). Returns the number found.
int check_finite(const google::protobuf::Message& message, const std::string& prefix,
                 Problems& problems);

}  // namespace despin::scenario
