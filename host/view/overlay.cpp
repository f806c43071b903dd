#include "view/overlay.hpp"

#include <algorithm>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {
void check_imgui_result(VkResult result) {
  if (result != VK_SUCCESS) throw Error(std::string("ImGui's Vulkan backend: ") + vk_result_name(result));
}
}  // namespace

namespace {

UniqueHandle<VkDescriptorPool> make_overlay_pool(Context& context) {
  // The backend allocates one combined image sampler (the font texture).
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = 4;
  info.poolSizeCount = 1;
  info.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
  context.name_object(uint64_t(pool), VK_OBJECT_TYPE_DESCRIPTOR_POOL, "overlay descriptor pool");
  VkDevice device = context.device();
  return UniqueHandle<VkDescriptorPool>(pool, [device](VkDescriptorPool p) { vkDestroyDescriptorPool(device, p, nullptr); });
}

}  // namespace

Overlay::ImGuiContextOwner::ImGuiContextOwner() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
}
Overlay::ImGuiContextOwner::~ImGuiContextOwner() { ImGui::DestroyContext(); }

Overlay::GlfwBackend::GlfwBackend(Window& window) {
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) throw Error("ImGui's GLFW backend did not start");
}
Overlay::GlfwBackend::~GlfwBackend() { ImGui_ImplGlfw_Shutdown(); }

Overlay::VulkanBackend::VulkanBackend(Context& c, VkDescriptorPool pool, const Swapchain& swapchain) : context(c) {
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = c.instance().get();
  init.PhysicalDevice = c.physical_device();
  init.Device = c.device();
  init.QueueFamily = c.queue_family();
  init.Queue = c.queue();
  init.DescriptorPool = pool;
  init.MinImageCount = swapchain.min_image_count();
  init.ImageCount = std::max(swapchain.image_count(), swapchain.min_image_count());
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui_result;
  if (!ImGui_ImplVulkan_Init(&init, swapchain.overlay_pass())) throw Error("ImGui's Vulkan backend did not start");
  bool fonts = false;
  try {
    c.submit_and_wait([&](VkCommandBuffer cmd) { fonts = ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  } catch (...) {
    ImGui_ImplVulkan_Shutdown();
    throw;
  }
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  if (!fonts) {
    ImGui_ImplVulkan_Shutdown();
    throw Error("ImGui's font texture could not be made");
  }
}
Overlay::VulkanBackend::~VulkanBackend() {
  vkDeviceWaitIdle(context.device());
  ImGui_ImplVulkan_Shutdown();
}

Overlay::Overlay(Context& context, Window& window, const Swapchain& swapchain)
    : pool_(make_overlay_pool(context)), glfw_(window), vulkan_(context, pool_.get(), swapchain) {}

void Overlay::swapchain_recreated(const Swapchain& swapchain) {
  ImGui_ImplVulkan_SetMinImageCount(swapchain.min_image_count());
}

void Overlay::begin_frame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Overlay::end_frame() { ImGui::Render(); }

void Overlay::record(VkCommandBuffer cmd, const Swapchain& swapchain, uint32_t image, bool visible) const {
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = swapchain.overlay_pass();
  begin.framebuffer = swapchain.framebuffer(image);
  begin.renderArea = {{0, 0}, swapchain.extent()};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  if (visible) ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

bool Overlay::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace vkrt::view
