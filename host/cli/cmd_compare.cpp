// vkrt compare A B [--json FILE]: RMSE, PSNR and mean FLIP of test image B
// against reference image A (host/image/image_error.hpp). No GPU.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "check.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "io/output_path.hpp"
#include "image/flip.hpp"
#include "image/image_error.hpp"

namespace vkrt::cli {

Command compare_command() {
  return {"compare", "REFERENCE TEST [options]",
          "Image error of TEST against REFERENCE: RMSE, PSNR, mean FLIP.",
          "Images: .png, .exr, .pfm (docs/commands.md \"Image error\"). Needs no GPU.",
          std::vector<Option>{{"--json", "FILE", "also write the figures as JSON", "none"}} + quiet_option(),
          ""};
}

int run_compare(int argc, char** argv) {
  Args args(argc, argv, 2, compare_command());
  if (args.help()) return print_help(compare_command(), args.help_all());
  apply_quiet(args);
  if (args.positional().size() != 2) throw Error("compare needs two images: REFERENCE TEST");
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);
  const std::string& path_a = args.positional()[0];
  const std::string& path_b = args.positional()[1];
  Image a = read_image(path_a), b = read_image(path_b);
  if (a.width != b.width || a.height != b.height)
    throw Error("image sizes differ: " + path_a + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                ", " + path_b + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
  ImageError e = compare_images(a, b);

  char psnr[32] = "inf";
  if (!std::isinf(e.psnr)) std::snprintf(psnr, sizeof(psnr), "%.2f", e.psnr);
  std::printf("%s vs %s: %ux%u  rmse %.6g  psnr %s dB  flip %.6f\n", path_a.c_str(), path_b.c_str(), a.width,
              a.height, e.rmse, psnr, e.flip);
  if (auto json_path = args.value("--json")) {
    nlohmann::json j = {{"a", path_a},       {"b", path_b},   {"width", a.width},
                        {"height", a.height}, {"rmse", e.rmse}, {"psnr", nullptr},
                        {"flip", e.flip},     {"ppd", FlipOptions{}.ppd}};
    if (std::isfinite(e.psnr)) j["psnr"] = e.psnr;
    write_text_file(*json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace vkrt::cli
