// Helper: run `stmt`, expect an exception of type E whose message contains `needle`.
#pragma once

#include <gtest/gtest.h>

#include <string>

#define DESPIN_EXPECT_THROW_MSG(stmt, E, needle)                                        \
  do {                                                                                  \
    bool despin_thrown = false;                                                         \
    try {                                                                               \
      stmt;                                                                             \
    } catch (const E& despin_e) {                                                       \
      despin_thrown = true;                                                             \
      EXPECT_NE(std::string(despin_e.what()).find(needle), std::string::npos)           \
          << "message: " << despin_e.what() << "\n  expected to contain: " << (needle); \
    }                                                                                   \
    EXPECT_TRUE(despin_thrown) << #stmt " did not throw " #E;                           \
  } while (0)
