#include "view/overlay.hpp"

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

Overlay::Overlay(Context& context, Window& window, const Swapchain& swapchain) : context_(context) {
  // The backend allocates one combined image sampler (the font texture).
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = 4;
  info.poolSizeCount = 1;
  info.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool_));
  context.name_object(uint64_t(pool_), VK_OBJECT_TYPE_DESCRIPTOR_POOL, "overlay descriptor pool");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
  ImGui_ImplGlfw_InitForVulkan(window.handle(), true);

  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = context.instance().get();
  init.PhysicalDevice = context.physical_device();
  init.Device = context.device();
  init.QueueFamily = context.queue_family();
  init.Queue = context.queue();
  init.DescriptorPool = pool_;
  init.MinImageCount = swapchain.min_image_count();
  init.ImageCount = std::max(swapchain.image_count(), swapchain.min_image_count());
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui_result;
  ImGui_ImplVulkan_Init(&init, swapchain.overlay_pass());
  context.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
  vkDeviceWaitIdle(context_.device());
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
}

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
