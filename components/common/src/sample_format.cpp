#include "vtol/common/sample_format.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>

namespace vtol::bus {

using reflect::FieldType;

namespace {
template <typename T>
T load(const void* sample, std::size_t offset) {
  T v;
  std::memcpy(&v, static_cast<const char*>(sample) + offset, sizeof(T));
  return v;
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
}  // namespace

std::string format_field(const void* sample, const reflect::FieldInfo& f) {
  char buf[64];
  switch (f.type) {
    case FieldType::kF64: std::snprintf(buf, sizeof buf, "%.17g", load<double>(sample, f.offset)); break;
    case FieldType::kF32: std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(load<float>(sample, f.offset))); break;
    case FieldType::kBool: return load<bool>(sample, f.offset) ? "1" : "0";
    case FieldType::kI16: std::snprintf(buf, sizeof buf, "%d", load<int16_t>(sample, f.offset)); break;
    case FieldType::kU16: std::snprintf(buf, sizeof buf, "%u", load<uint16_t>(sample, f.offset)); break;
    case FieldType::kU8: std::snprintf(buf, sizeof buf, "%u", load<uint8_t>(sample, f.offset)); break;
    case FieldType::kI32: std::snprintf(buf, sizeof buf, "%" PRId32, load<int32_t>(sample, f.offset)); break;
    case FieldType::kU32: std::snprintf(buf, sizeof buf, "%" PRIu32, load<uint32_t>(sample, f.offset)); break;
    case FieldType::kI64: std::snprintf(buf, sizeof buf, "%" PRId64, load<int64_t>(sample, f.offset)); break;
    case FieldType::kU64: std::snprintf(buf, sizeof buf, "%" PRIu64, load<uint64_t>(sample, f.offset)); break;
    case FieldType::kString: {
      const char* s = static_cast<const char*>(sample) + f.offset;
      return std::string(s, strnlen(s, f.capacity));
    }
    case FieldType::kEnum: {
      const int32_t v = load<int32_t>(sample, f.offset);
      if (v >= 0 && static_cast<std::size_t>(v) < f.enum_count) return f.enum_names[v];
      return std::to_string(v);
    }
  }
  return buf;
}

std::string csv_header(const reflect::TypeInfo& type) {
  std::string out;
  for (const auto& f : *type.fields) {
    if (!out.empty()) out += ',';
    out += f.name;
    if (*f.unit) out += std::string(" [") + f.unit + "]";
  }
  return out;
}

std::string csv_row(const reflect::TypeInfo& type, const void* sample) {
  std::string out;
  bool first = true;
  for (const auto& f : *type.fields) {
    if (!first) out += ',';
    first = false;
    out += csv_quote(format_field(sample, f));
  }
  return out;
}

std::string readable(const reflect::TypeInfo& type, const void* sample) {
  std::string out;
  for (const auto& f : *type.fields) {
    out += f.name;
    out += ": ";
    out += format_field(sample, f);
    if (*f.unit) out += std::string(" ") + f.unit;
    out += '\n';
  }
  return out;
}

}  // namespace vtol::bus
