#pragma once
// Checked reading of JSON files (genomes, checkpoints, manifests): the JSON counterpart of
// TomlReader. A missing member, a wrong type, a number out of range or a member that nothing
// reads is a UserError "<where>.<key>: ...", so that a damaged or hand-edited file fails with
// a message naming the field instead of an exception from the JSON library or a bad value
// deep inside a run.
#include <cstdint>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace forage {

// Parses JSON text; a syntax error is a UserError naming `where` and the byte offset.
nlohmann::json parse_json(const std::string& text, const std::string& where);

namespace json_field {
const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where);
int64_t integer(const nlohmann::json& j, const char* key, const std::string& where);
// An integer in [lo, hi].
int64_t integer(const nlohmann::json& j, const char* key, const std::string& where, int64_t lo,
                int64_t hi);
uint64_t unsigned_integer(const nlohmann::json& j, const char* key, const std::string& where);
double number(const nlohmann::json& j, const char* key, const std::string& where);
bool boolean(const nlohmann::json& j, const char* key, const std::string& where);
std::string string(const nlohmann::json& j, const char* key, const std::string& where);
const nlohmann::json& array(const nlohmann::json& j, const char* key, const std::string& where);
// Element `i` of an array as an integer in [lo, hi] ("<where>[i]: ...").
int64_t element(const nlohmann::json& a, std::size_t i, const std::string& where, int64_t lo,
                int64_t hi);
// A UserError naming the first member of object `j` that is not one of `keys` (a typo must
// not be silently ignored, as in TOML files).
void only_keys(const nlohmann::json& j, std::initializer_list<const char*> keys,
               const std::string& where);
}  // namespace json_field

}  // namespace forage
