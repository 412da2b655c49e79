// Reports every NaN or infinite floating-point field, unnamed enum number and string with a
// NUL byte of a message, anywhere in its tree.
#pragma once

#include <string>

#include "scenario/scenario_error.hpp"

namespace google::protobuf {
class Message;
}

namespace despin::scenario {

// Adds "file: prefix.path = nan unit: must be a finite number" for each non-finite double or
// float (singular or repeated, in any sub-message); "file: path = 7: not a value of Enum;
// allowed: A, B" for an enum number the schema does not name; "file: path: contains a NUL
// byte at offset N" for a string. Returns the number found.
int check_finite(const google::protobuf::Message& message, const std::string& prefix,
                 Problems& problems);

}  // namespace despin::scenario
