#pragma once
// The database file's annex: what describes the data without changing it (clip provenance, the optional
// upper-body roles). It is stored after the payload with its own checksum and is not part of the id, so
// describing a database better never unties the policies trained on it.
#include <cstdint>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

std::vector<uint8_t> database_annex(const Database& db);
// Reads an annex into db (whose payload is already parsed); throws std::runtime_error naming the field.
void parse_database_annex(const uint8_t* bytes, size_t size, Database& db);

}  // namespace mmrl
