#pragma once

// EXPECT_THROWS_MESSAGE(statement, Exception, message): `statement` throws `Exception`
// whose what() is exactly `message` (the project checks error messages exactly: they are
// what a user reads).

#include <exception>
#include <string>

#include <gtest/gtest.h>

#define EXPECT_THROWS_MESSAGE(statement, Exception, message)                                       \
  do {                                                                                             \
    try {                                                                                          \
      statement;                                                                                   \
      ADD_FAILURE() << "expected " #Exception " from " #statement ", but nothing was thrown";     \
    } catch (const Exception& thrown_) {                                                           \
      EXPECT_EQ(std::string(thrown_.what()), std::string(message)) << "from " #statement;          \
    } catch (const std::exception& other_) {                                                       \
      ADD_FAILURE() << "expected " #Exception " from " #statement ", got another: " << other_.what(); \
    }                                                                                              \
  } while (false)
