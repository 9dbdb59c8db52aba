#pragma once

#include <vector>

// rinscal-bench archive [--sessions N ...] [--backend sqlite|pg|both]: the
// archive at N sessions (default 10,000 and 100,000), on an SQLite file and a
// private PostgreSQL server (archive_study.cpp).
int archive_study(const std::vector<int>& sizes, bool sqlite, bool postgresql);
