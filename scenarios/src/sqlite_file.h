// The SQLite plumbing the scene and episode stores share. Private to the scenarios library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace s2sim::scenarios {

// A prepared statement; every SQLite error becomes an InputError "<path>: <sqlite message>".
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() { return stmt_; }
  // SQLITE_ROW -> true, SQLITE_DONE -> false, anything else throws.
  bool step();
  void bind(int i, std::string_view s);
  void bind(int i, std::int64_t v);
  void bind(int i, double v);
  void bind_blob(int i, std::string_view b);
  std::string text(int col);
  std::int64_t integer(int col);
  double real(int col);
  const void* blob(int col, std::size_t& size);

 private:
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& path_;
};

void exec(sqlite3* db, const char* sql, const std::string& path);

// The first column of the pragma's first row, 0 without a row.
std::int64_t pragma_int(sqlite3* db, const char* pragma, const std::string& path);

// The key/value table "meta"; a failure reads "<path>: damaged <store> (meta table: ...)".
std::map<std::string, std::string> read_meta(sqlite3* db, const std::string& path,
                                             const char* store);

// zlib at level 6, the level both stores were written with.
std::string deflate_bytes(std::string_view raw);

}  // namespace s2sim::scenarios
