// SPDX-License-Identifier: GPL-3.0-or-later
// main() of the suites that load plugin modules: Qt's plugin loader wants an
// application object.
#include <gtest/gtest.h>

#include <QCoreApplication>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
