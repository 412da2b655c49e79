// Finiteness walk over a message tree by reflection.
#include "scenario/finite_check.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <cmath>
#include <vector>

namespace despin::scenario {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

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
  for (const FieldDescriptor* f : fields) {
    const std::string path = child(prefix, f->name());
    if (f->is_repeated()) {
      const int n = r->FieldSize(m, f);
      for (int i = 0; i < n; ++i) {
        const std::string item = path + "[" + std::to_string(i) + "]";
        switch (f->cpp_type()) {
          case FieldDescriptor::CPPTYPE_DOUBLE: report(item, r->GetRepeatedDouble(m, f, i)); break;
          case FieldDescriptor::CPPTYPE_FLOAT: report(item, r->GetRepeatedFloat(m, f, i)); break;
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
