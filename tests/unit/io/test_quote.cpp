#include <gtest/gtest.h>

#include <string>

#include "core/config/settings.h"
#include "core/input/input_script.h"
#include "core/io/quote.h"

namespace sky {
namespace {

TEST(Quote, CutsLongTextAndEscapesWhatIsNotPrintable) {
  EXPECT_EQ(quote("abc"), "'abc'");
  EXPECT_EQ(quote(std::string("a\0b\x1b[2J\\", 8)), "'a\\x00b\\x1b[2J\\x5c'");
  EXPECT_EQ(quote(std::string(100, 'x')), "'" + std::string(60, 'x') + "...' (100 bytes)");
  EXPECT_EQ(quote("caf\xc3\xa9"), "'caf\\xc3\\xa9'");
  EXPECT_EQ(quote(std::string(5000, 'p'), kQuotedPath).size(), 1 + 4096 + std::string("...' (5000 bytes)").size());
}

TEST(Quote, SettingsAndScriptsSayBadInputAlike) {
  // A megabyte token, or binary bytes, in a flag or a script: the message is short and plain.
  const std::string huge(1 << 20, 'z'), binary("\x01\x02\0\x7f", 4);
  const std::string flag = parseSettings({"--heading", huge}, ParseMode::Strict).error;
  const std::string script = parseInputScript("0 press " + huge + "\n").error;
  for (const std::string& message : {flag, script}) {
    EXPECT_LT(message.size(), 200u) << message.substr(0, 200);
    EXPECT_NE(message.find("(1048576 bytes)"), std::string::npos) << message.substr(0, 200);
  }
  const std::string flagBinary = parseSettings({"--heading", binary}, ParseMode::Strict).error;
  const std::string scriptBinary = parseInputScript("0 press " + binary + "\n").error;
  for (const std::string& message : {flagBinary, scriptBinary}) {
    EXPECT_NE(message.find("'\\x01\\x02\\x00\\x7f'"), std::string::npos) << message;
    for (const char c : message) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << message;
  }
}

}  // namespace
}  // namespace sky
