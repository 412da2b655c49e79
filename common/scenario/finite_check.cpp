// Field walk over a message tree by reflection: non-finite numbers, enum numbers the schema
// does not name, and strings with a NUL byte.
#include "scenario/finite_check.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <cmath>
#include <vector>

namespace despin::scenario {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

std::string enum_names(const FieldDescriptor* f) {
  std::string s;
  for (int i = 0; i < f->enum_type()->value_count(); ++i)
    s += (i ? ", " : "") + f->enum_type()->value(i)->name();
  return s;
}

std::string child(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

int walk(const Message& m, const std::string& prefix, Problems& problems) {
  const auto* r = m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  r->ListFields(m, &fields);
  int found = 0;
  auto report = [&](const std::string& path, double v) {
    if (std::isfinite(v)) return;
    problems.add_value(path, v, "must be a finite number");
    ++found;
  };
  // proto3 enums are open: the text parser stores any number; the cores would read an
  // unnamed one as the default, so it is refused here (as --set refuses it).
  auto report_enum = [&](const std::string& path, const FieldDescriptor* f, int number) {
    if (f->enum_type()->FindValueByNumber(number) != nullptr) return;
    problems.add(path + " = " + std::to_string(number) + ": not a value of " +
                 f->enum_type()->name() + "; allowed: " + enum_names(f));
    ++found;
  };
  // A NUL would silently truncate a path handed to the operating system.
  auto report_string = [&](const std::string& path, const std::string& v) {
    const size_t nul = v.find('\0');
    if (nul == std::string::npos) return;
    problems.add(path + ": contains a NUL byte at offset " + std::to_string(nul) +
                 " (\\0 is not allowed in a string)");
    ++found;
  };
  for (const FieldDescriptor* f : fields) {
    const std::string path = child(prefix, f->name());
    if (f->is_repeated()) {
      const int n = r->FieldSize(m, f);
      for (int i = 0; i < n; ++i) {
        const std::string item = path + "[" + std::to_string(i) + "]";
        switch (f->cpp_type()) {
          case FieldDescriptor::CPPTYPE_DOUBLE: report(item, r->GetRepeatedDouble(m, f, i)); break;
          case FieldDescriptor::CPPTYPE_FLOAT: report(item, r->GetRepeatedFloat(m, f, i)); break;
          case FieldDescriptor::CPPTYPE_ENUM: report_enum(item, f, r->GetRepeatedEnumValue(m, f, i)); break;
          case FieldDescriptor::CPPTYPE_STRING: report_string(item, r->GetRepeatedString(m, f, i)); break;
          case FieldDescriptor::CPPTYPE_MESSAGE:
            found += walk(r->GetRepeatedMessage(m, f, i), item, problems);
            break;
          default: break;
        }
      }
      continue;
    }
    switch (f->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE: report(path, r->GetDouble(m, f)); break;
      case FieldDescriptor::CPPTYPE_FLOAT: report(path, r->GetFloat(m, f)); break;
      case FieldDescriptor::CPPTYPE_ENUM: report_enum(path, f, r->GetEnumValue(m, f)); break;
      case FieldDescriptor::CPPTYPE_STRING: report_string(path, r->GetString(m, f)); break;
      case FieldDescriptor::CPPTYPE_MESSAGE: found += walk(r->GetMessage(m, f), path, problems); break;
      default: break;
    }
  }
  return found;
}

}  // namespace

int check_finite(const Message& message, const std::string& prefix, Problems& problems) {
  return walk(message, prefix, problems);
}

}  // namespace despin::scenario
