// Text forms of any topic sample, driven by the generated field tables: a readable
// `field: value unit` listing (echo) and CSV header/rows (record). Doubles print with 17
// significant digits so a recording round-trips exactly (determinism checks compare them).
#pragma once

#include <string>

#include "vtol_idl_reflection.hpp"

namespace vtol::bus {

std::string format_field(const void* sample, const reflect::FieldInfo& field);
// `name [unit]` columns, comma separated.
std::string csv_header(const reflect::TypeInfo& type);
std::string csv_row(const reflect::TypeInfo& type, const void* sample);
// One `name: value [unit]` line per field; arrays of an unused tail are kept (flat schema).
std::string readable(const reflect::TypeInfo& type, const void* sample);

}  // namespace vtol::bus
