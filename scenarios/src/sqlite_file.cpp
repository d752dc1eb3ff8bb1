#include "sqlite_file.h"

#include <stdexcept>

#include <sqlite3.h>
#include <zlib.h>

#include <s2sim/sim/input_error.h>

namespace s2sim::scenarios {

Statement::Statement(sqlite3* db, const char* sql, const std::string& path) : path_(path) {
  if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
    throw InputError(path + ": " + sqlite3_errmsg(db));
  }
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw InputError(path_ + ": " + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
}

void Statement::bind(int i, std::string_view s) {
  sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
}

void Statement::bind(int i, std::int64_t v) {
  sqlite3_bind_int64(stmt_, i, v);
}

void Statement::bind(int i, double v) {
  sqlite3_bind_double(stmt_, i, v);
}

void Statement::bind_blob(int i, std::string_view b) {
  sqlite3_bind_blob(stmt_, i, b.data(), static_cast<int>(b.size()), SQLITE_TRANSIENT);
}

std::string Statement::text(int col) {
  const auto* p = sqlite3_column_text(stmt_, col);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
           : std::string();
}

std::int64_t Statement::integer(int col) {
  return sqlite3_column_int64(stmt_, col);
}

double Statement::real(int col) {
  return sqlite3_column_double(stmt_, col);
}

const void* Statement::blob(int col, std::size_t& size) {
  const void* p = sqlite3_column_blob(stmt_, col);
  size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col));
  return p;
}

void exec(sqlite3* db, const char* sql, const std::string& path) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw InputError(path + ": " + msg);
  }
}

std::int64_t pragma_int(sqlite3* db, const char* pragma, const std::string& path) {
  Statement st(db, pragma, path);
  if (!st.step()) return 0;
  return st.integer(0);
}

std::map<std::string, std::string> read_meta(sqlite3* db, const std::string& path,
                                             const char* store) {
  std::map<std::string, std::string> meta;
  try {
    Statement st(db, "SELECT key, value FROM meta", path);
    while (st.step()) meta[st.text(0)] = st.text(1);
  } catch (const InputError& e) {
    throw InputError(path + ": damaged " + store + " (meta table: " + e.what() + ")");
  }
  return meta;
}

std::string deflate_bytes(std::string_view raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                6) != Z_OK) {
    throw std::runtime_error("zlib compression failed");
  }
  out.resize(size);
  return out;
}

}  // namespace s2sim::scenarios
