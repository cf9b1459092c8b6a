#pragma once
// The database's content as little-endian bytes (the file payload) and its hash, the database id.
#include <cstdint>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

// 2 added the annex (database_annex.h) after the payload; version 1 files still load.
constexpr uint32_t kDatabaseFormatVersion = 2;

std::vector<uint8_t> database_payload(const Database& db);
// Parses a payload; throws std::runtime_error naming what is inconsistent. Does not set id.
Database parse_database_payload(const uint8_t* bytes, size_t size);
uint64_t database_content_hash(const Database& db);

}  // namespace mmrl
