// Reflection-based overrides.
#include "scenario/override.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <cerrno>
#include <cstdlib>
#include <limits>
#include <memory>

namespace despin::scenario {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot == std::string::npos ? std::string::npos
                                                                 : dot - begin));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return parts;
}

std::string available_fields(const Descriptor* d) {
  std::string s;
  for (int i = 0; i < d->field_count(); ++i) {
    if (!s.empty()) s += ", ";
    s += d->field(i)->name();
  }
  return s.empty() ? "(none)" : s;
}

std::string type_name(const FieldDescriptor* f) {
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM) {
    std::string s = "enum " + f->enum_type()->full_name() + " (";
    for (int i = 0; i < f->enum_type()->value_count(); ++i) {
      if (i > 0) s += ", ";
      s += f->enum_type()->value(i)->name();
    }
    return s + ")";
  }
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE)
    return "message " + f->message_type()->full_name();
  return f->type_name();
}

bool parse_double(const std::string& v, double& out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return end == v.c_str() + v.size() && errno != ERANGE;
}

bool parse_int(const std::string& v, long long lo, long long hi, long long& out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(v.c_str(), &end, 10);
  return end == v.c_str() + v.size() && errno != ERANGE && out >= lo && out <= hi;
}

bool parse_uint(const std::string& v, unsigned long long hi, unsigned long long& out) {
  if (v.empty() || v[0] == '-' || v[0] == '+') return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoull(v.c_str(), &end, 10);
  return end == v.c_str() + v.size() && errno != ERANGE && out <= hi;
}

// Sets a scalar field from text; false when the text does not parse as the field's type.
bool set_scalar(Message& m, const FieldDescriptor* f, const std::string& v) {
  const Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      double d;
      if (!parse_double(v, d)) return false;
      r->SetDouble(&m, f, d);
      return true;
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      double d;
      if (!parse_double(v, d)) return false;
      r->SetFloat(&m, f, static_cast<float>(d));
      return true;
    }
    case FieldDescriptor::CPPTYPE_INT32: {
      long long i;
      if (!parse_int(v, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(),
                     i))
        return false;
      r->SetInt32(&m, f, static_cast<int32_t>(i));
      return true;
    }
    case FieldDescriptor::CPPTYPE_INT64: {
      long long i;
      if (!parse_int(v, std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::max(),
                     i))
        return false;
      r->SetInt64(&m, f, static_cast<int64_t>(i));
      return true;
    }
    case FieldDescriptor::CPPTYPE_UINT32: {
      unsigned long long u;
      if (!parse_uint(v, std::numeric_limits<uint32_t>::max(), u)) return false;
      r->SetUInt32(&m, f, static_cast<uint32_t>(u));
      return true;
    }
    case FieldDescriptor::CPPTYPE_UINT64: {
      unsigned long long u;
      if (!parse_uint(v, std::numeric_limits<uint64_t>::max(), u)) return false;
      r->SetUInt64(&m, f, static_cast<uint64_t>(u));
      return true;
    }
    case FieldDescriptor::CPPTYPE_BOOL: {
      if (v == "true" || v == "1") {
        r->SetBool(&m, f, true);
      } else if (v == "false" || v == "0") {
        r->SetBool(&m, f, false);
      } else {
        return false;
      }
      return true;
    }
    case FieldDescriptor::CPPTYPE_STRING:
      r->SetString(&m, f, v);
      return true;
    case FieldDescriptor::CPPTYPE_ENUM: {
      const auto* e = f->enum_type()->FindValueByName(v);
      if (e == nullptr) {
        long long i;
        if (!parse_int(v, std::numeric_limits<int32_t>::min(),
                       std::numeric_limits<int32_t>::max(), i))
          return false;
        e = f->enum_type()->FindValueByNumber(static_cast<int>(i));
        if (e == nullptr) return false;
      }
      r->SetEnum(&m, f, e);
      return true;
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return false;
  }
  return false;
}

}  // namespace

Override parse_override(const std::string& text) {
  const size_t eq = text.find('=');
  const std::string where = "override '" + text + "': ";
  if (eq == std::string::npos)
    throw ScenarioError({where + "expected field.path=value (no '=' found)"});
  Override ov{text.substr(0, eq), text.substr(eq + 1)};
  if (ov.path.empty()) throw ScenarioError({where + "empty field path before '='"});
  for (const auto& part : split_path(ov.path))
    if (part.empty())
      throw ScenarioError({where + "field path '" + ov.path + "' has an empty component"});
  return ov;
}

bool apply_override(Message& root, const Override& ov, Problems& problems) {
  const std::string where = "override '" + ov.path + "=" + ov.value + "': ";
  const auto parts = split_path(ov.path);

  // Work on a copy so a failure leaves `root` exactly as it was.
  std::unique_ptr<Message> copy(root.New());
  copy->CopyFrom(root);
  Message* m = copy.get();
  std::string walked;
  for (size_t i = 0; i < parts.size(); ++i) {
    const Descriptor* d = m->GetDescriptor();
    const FieldDescriptor* f = d->FindFieldByName(parts[i]);
    const std::string at = walked.empty() ? d->full_name() : walked + " (" + d->full_name() + ")";
    if (f == nullptr) {
      problems.add(where + "bad path '" + ov.path + "': no field '" + parts[i] + "' in " + at +
                   "; available fields: " + available_fields(d));
      return false;
    }
    walked += (walked.empty() ? "" : ".") + parts[i];
    if (f->is_repeated()) {
      problems.add(where + "bad path '" + ov.path + "': '" + walked +
                   "' is a repeated field; overrides set singular fields only");
      return false;
    }
    const bool last = i + 1 == parts.size();
    if (!last) {
      if (f->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
        problems.add(where + "bad path '" + ov.path + "': '" + walked + "' is a " +
                     type_name(f) + ", not a message, so it has no field '" + parts[i + 1] +
                     "'");
        return false;
      }
      m = m->GetReflection()->MutableMessage(m, f);
      continue;
    }
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      problems.add(where + "bad path '" + ov.path + "': '" + walked + "' is a " +
                   type_name(f) + "; name one of its fields: " +
                   available_fields(f->message_type()));
      return false;
    }
    if (!set_scalar(*m, f, ov.value)) {
      problems.add(where + "bad value '" + ov.value + "' for field '" + walked +
                   "' of type " + type_name(f));
      return false;
    }
  }
  root.CopyFrom(*copy);
  return true;
}

}  // namespace despin::scenario
