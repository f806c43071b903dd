// vkrt info: every Vulkan device, its driver, and the features vkrt uses.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "vk/device_info.hpp"
#include "vk/instance.hpp"

namespace vkrt::cli {
namespace {

const char* yes_no(bool b) { return b ? "yes" : "no"; }

void print_device(const DeviceInfo& d, bool selected) {
  std::printf("%s[%u] %s (%s)\n", selected ? "* " : "  ", d.index, d.name.c_str(), d.type.c_str());
  std::printf("      driver: %s %s, Vulkan %s\n", d.driver_name.c_str(), d.driver_info.c_str(), d.api_version.c_str());
  std::printf("      device-local memory: %.1f GiB, maxStorageBufferRange: %llu bytes\n",
              double(d.device_local_bytes) / (1ull << 30), (unsigned long long)d.max_storage_buffer_range);
  std::printf("      subgroup size: %u (basic %s, arithmetic %s, ballot %s, shuffle %s)\n", d.subgroup_size,
              yes_no(d.subgroup_basic), yes_no(d.subgroup_arithmetic), yes_no(d.subgroup_ballot),
              yes_no(d.subgroup_shuffle));
  std::printf("      shaderInt64: %s (not required: 64-bit keys use 32-bit words)\n", yes_no(d.shader_int64));
  std::printf("      timestamps: %s (%u valid bits, %.3f ns/tick)\n", yes_no(d.timestamp_valid_bits > 0),
              d.timestamp_valid_bits, d.timestamp_period_ns);
  std::printf("      ray query + acceleration structures: %s (driver comparison)\n", yes_no(d.ray_query));
  std::printf("      float32 denorm flush-to-zero: %s, signed zero/inf/NaN preserve: %s\n",
              yes_no(d.denorm_flush_to_zero_f32), yes_no(d.signed_zero_inf_nan_preserve_f32));
  auto missing = d.missing_required();
  if (missing.empty()) {
    std::printf("      usable by vkrt: yes\n");
  } else {
    for (const auto& m : missing) std::printf("      usable by vkrt: no, lacks %s\n", m.c_str());
  }
}

}  // namespace

Command info_command() {
  return {"info", "[options]",
          "List the Vulkan devices and the features vkrt uses.",
          "* marks the device vkrt would use; exit code 1 when none is usable.", device_option_group(), ""};
}

int run_info(int argc, char** argv) {
  Args args(argc, argv, 2, info_command());
  if (args.help()) return print_help(info_command(), args.help_all());
  Instance instance(args.flag("--validation"));
  std::vector<DeviceInfo> devices;
  auto handles = instance.physical_devices();
  for (uint32_t i = 0; i < handles.size(); ++i) devices.push_back(describe_device(handles[i], i));
  uint32_t selected = UINT32_MAX;
  try {
    selected = select_device(devices, args.value_or("--device", "")).index;
  } catch (const Error& e) {
    std::fprintf(stderr, "vkrt info: %s\n", e.what());
  }
  std::printf("Vulkan devices (* = the one vkrt would use):\n");
  for (const auto& d : devices) print_device(d, d.index == selected);
  return selected == UINT32_MAX ? 1 : 0;
}

}  // namespace vkrt::cli
