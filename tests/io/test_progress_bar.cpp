#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "rheochaos/io/progress_bar.hpp"

namespace rheochaos::io {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int ch; (ch = std::fgetc(f)) != EOF;) text += static_cast<char>(ch);
  return text;
}

TEST(ProgressBar, FormatsFractionTimeRateAndEta) {
  const auto text = format_progress(5.0, 0.0, 10.0, 2.5, 10);
  EXPECT_EQ(text, "[#####     ]  50.0%  t = 5 / 10  rate 2.5 /s  ETA 2s");
  EXPECT_EQ(format_progress(0.0, 0.0, 10.0, 0.0, 4), "[    ]   0.0%  t = 0 / 10  rate --  ETA --");
  // A resumed run counts from its own start; t beyond t_end is clamped.
  EXPECT_EQ(format_progress(12.0, 4.0, 10.0, 1.0, 2).substr(0, 11), "[##] 100.0%");
  EXPECT_NE(format_progress(7.0, 4.0, 10.0, 1.0, 6).find(" 50.0%"), std::string::npos);
}

TEST(ProgressBar, FormatsDurations) {
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(187), "3m07s");
  EXPECT_EQ(format_duration(7500), "2h05m");
  EXPECT_EQ(format_duration(-1), "--");
}

TEST(ProgressBar, IsQuietWhenTheStreamIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(0.0, 1.0, f);  // automatic: a regular file is no TTY
    EXPECT_FALSE(bar.enabled());
    bar.update(0.5);
    bar.finish();
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(ProgressBar, DrawsInPlaceWhenForced) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(0.0, 2.0, f, ProgressBar::Mode::always, 0.0);
    EXPECT_TRUE(bar.enabled());
    bar.update(1.0);
    bar.update(2.0);
  }  // destructor finishes the line
  const auto text = contents(f);
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find(" 50.0%"), std::string::npos);
  EXPECT_NE(text.find("100.0%  t = 2 / 2"), std::string::npos);
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line, redrawn with '\r'
  std::fclose(f);
}

}  // namespace
}  // namespace rheochaos::io
