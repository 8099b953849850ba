// Without a Vulkan device the renderer says so and `toonc render` exits with
// kEnvironmentMissing (5): never a fake pass. The device is hidden by pointing the Vulkan
// loader at an ICD list that names no driver.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "render/renderer.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

std::string empty_icd_file() {
  std::string path = testing::test_output_dir() + "/empty_icd.json";
  std::ofstream(path) << "{}\n";
  return path;
}

TEST(DeviceMissing, CliExitsFiveWithTheDocumentedMessage) {
  std::string icd = empty_icd_file(), err;
  std::string png = testing::test_output_dir() + "/never_written.png";
  std::remove(png.c_str());
  // The loader variables go in front of the command (run_cli has no environment option).
  std::string cmd = "VK_ICD_FILENAMES=" + icd + " VK_DRIVER_FILES=" + icd + " " + TOONC_CLI_PATH + " render " +
                    test::source_path("style_presets/study.json") + " -o " + png + " 2>" +
                    testing::test_output_dir() + "/missing_err.txt";
  int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
  err = test::read_text(testing::test_output_dir() + "/missing_err.txt");
  EXPECT_NE(err.find(render::kNoVulkanDeviceMessage), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(png).good()) << "an image was written without a device";
}

TEST(DeviceMissing, UnknownDeviceNameIsAnEnvironmentError) {
  render::RenderError error;
  auto r = render::Renderer::create("no-such-gpu-xyz", &error);
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(error.kind, render::RenderErrorKind::EnvironmentMissing);
  EXPECT_NE(error.message.find("no Vulkan device named `no-such-gpu-xyz`"), std::string::npos) << error.message;
}

TEST(DeviceMissing, LavapipeIsPickedByDefault) {
  std::string why;
  render::Renderer* r = testing::shared_renderer(&why);
  ASSERT_NE(r, nullptr) << why;
  EXPECT_NE(r->device_name().find("llvmpipe"), std::string::npos) << r->device_name();
}

}  // namespace
}  // namespace toonc
