// The session the end-to-end tests share: the database ctest's `test_database` fixture built
// (CHROMOCAP_TEST_DB) opened with default settings, once per test suite.
#pragma once

#include "session.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

namespace chromocap::testing {

inline std::string testDatabasePath() {
  const char* path = std::getenv("CHROMOCAP_TEST_DB");
  return path ? path : "";
}

// For SetUpTestSuite: opens the test database into `session` (owned by the caller; delete it in
// TearDownTestSuite), or fails the suite with the session's message.
inline void openTestSession(eval::Session*& session) {
  eval::SessionOptions options;
  options.database = testDatabasePath();
  auto opened = eval::openSession(options);
  ASSERT_TRUE(opened) << opened.message();
  session = std::move(opened.value()).release();
}

}  // namespace chromocap::testing
