// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "meshqa/registry.h"

namespace meshqa {
namespace {

bool mentions(const std::vector<LoadProblem>& problems, const std::string& file_part, const std::string& text) {
  for (const auto& p : problems)
    if (p.file.find(file_part) != std::string::npos && p.message.find(text) != std::string::npos) return true;
  return false;
}

TEST(Registry, LoadsTheBuiltPlugins) {
  PluginRegistry registry;
  registry.load_directory(MESHQA_PLUGIN_DIR);
  EXPECT_TRUE(registry.problems().empty())
      << registry.problems().front().file << ": " << registry.problems().front().message;
  ASSERT_NE(registry.find_filter("laplacian"), nullptr);
  ASSERT_NE(registry.find_metric("3drwpsnr"), nullptr);
  ASSERT_NE(registry.find_metric("hausdorff"), nullptr);
  EXPECT_NE(registry.source_of("laplacian").find("meshqa_plugin_laplacian"), std::string::npos);
  EXPECT_FALSE(registry.find_metric("3drwpsnr")->info().citation.empty());
}

TEST(Registry, RefusesOtherInterfaceVersionsAndKeepsGoing) {
  PluginRegistry registry;
  registry.load_directory(MESHQA_FIXTURE_PLUGIN_DIR);
  registry.load_directory(MESHQA_PLUGIN_DIR);
  EXPECT_TRUE(mentions(registry.problems(), "fixture_plugin_future",
                       "built for plugin interface 99, but this meshqa provides interface 3"));
  EXPECT_TRUE(mentions(registry.problems(), "fixture_plugin_cgal", "built against CGAL 4.14"));
  EXPECT_TRUE(mentions(registry.problems(), "fixture_plugin_qt",
                       "built for plugin interface 2 or older (a Qt plugin), but this meshqa provides interface 3"));
  EXPECT_NE(registry.find_filter("laplacian"), nullptr);
  EXPECT_NE(registry.find_metric("3drwpsnr"), nullptr);
}

TEST(Registry, ReportsFilesThatAreNotPlugins) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QFile junk(dir.filePath("libjunk.so"));
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write("this is not a shared library");
  junk.close();
  QFile empty(dir.filePath("libempty.so"));
  ASSERT_TRUE(empty.open(QIODevice::WriteOnly));
  empty.close();
  // A module cut short, as by a copy that failed: its section table is missing.
  PluginRegistry real;
  real.load_directory(MESHQA_PLUGIN_DIR);
  QFile module(QString::fromStdString(real.source_of("laplacian")));
  ASSERT_TRUE(module.open(QIODevice::ReadOnly));
  QFile cut(dir.filePath("libcut.so"));
  ASSERT_TRUE(cut.open(QIODevice::WriteOnly));
  cut.write(module.read(4096));
  cut.close();
  PluginRegistry registry;
  registry.load_directory(dir.path().toStdString());
  EXPECT_TRUE(mentions(registry.problems(), "libjunk.so", "not a shared library (no ELF header)"));
  EXPECT_TRUE(mentions(registry.problems(), "libempty.so", "an empty file (0 bytes), not a plugin"));
  EXPECT_TRUE(mentions(registry.problems(), "libcut.so", "a truncated ELF file"));
}

TEST(Registry, SameDirectoryTwiceLoadsOnceAndDuplicateIdsAreReported) {
  PluginRegistry registry;
  registry.load_directory(MESHQA_PLUGIN_DIR);
  const std::size_t metrics = registry.metrics().size();
  registry.load_directory(MESHQA_PLUGIN_DIR);
  EXPECT_EQ(registry.metrics().size(), metrics);
  EXPECT_TRUE(registry.problems().empty());

  // A copy of a module under another name provides the same ids: refused by id.
  QTemporaryDir dir;
  QString source = QString::fromStdString(registry.source_of("laplacian"));
  ASSERT_TRUE(QFile::copy(source, dir.filePath("copy_of_laplacian.so")));
  registry.load_directory(dir.path().toStdString());
  EXPECT_TRUE(mentions(registry.problems(), "copy_of_laplacian", "already provides"));
}

TEST(Registry, PluginPathEnvironmentVariableComesFirst) {
  qputenv("MESHQA_PLUGIN_PATH", "/nonexistent/a:/nonexistent/b");
  auto dirs = PluginRegistry::default_locations();
  qunsetenv("MESHQA_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/nonexistent/a");
  EXPECT_EQ(dirs[1], "/nonexistent/b");
}

}  // namespace
}  // namespace meshqa
