#include "view/swapchain.hpp"

#include <algorithm>
#include <cstdio>

#include "vk/vk_check.hpp"
#include "util/nearest_name.hpp"

namespace vkrt::view {

VkPresentModeKHR parse_present_mode(const std::string& name) {
  if (name == "fifo") return VK_PRESENT_MODE_FIFO_KHR;
  if (name == "mailbox") return VK_PRESENT_MODE_MAILBOX_KHR;
  if (name == "immediate") return VK_PRESENT_MODE_IMMEDIATE_KHR;
  throw Error(unknown_name_message("present mode", name, {"fifo", "mailbox", "immediate"}));
}

std::string present_mode_name(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo-relaxed";
    default: return "other";
  }
}

namespace {

// 8-bit UNORM formats first: the display image holds sRGB-encoded codes,
// which a UNORM swapchain shows as they are (an _SRGB one would encode
// them a second time).
VkSurfaceFormatKHR choose_format(Context& context) {
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count, formats.data()));
  if (formats.empty()) throw Error("the window's surface offers no formats");
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_A8B8G8R8_UNORM_PACK32})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  std::fprintf(stderr, "vkrt view: warning: the surface has no 8-bit UNORM format; colours will look too bright\n");
  return formats[0];
}

VkPresentModeKHR choose_present_mode(Context& context, VkPresentModeKHR requested) {
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), context.surface(), &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), context.surface(), &count,
                                                     modes.data()));
  if (std::find(modes.begin(), modes.end(), requested) != modes.end()) return requested;
  std::fprintf(stderr, "vkrt view: the surface does not offer present mode %s; using fifo\n",
               present_mode_name(requested).c_str());
  return VK_PRESENT_MODE_FIFO_KHR;
}

// Load the blitted image, draw the overlay on it, leave it for present.
VkRenderPass make_overlay_pass(VkDevice device, VkFormat format) {
  VkAttachmentDescription colour{};
  colour.format = format;
  colour.samples = VK_SAMPLE_COUNT_1_BIT;
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  colour.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  colour.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  // The blit's writes -> the overlay's loads and writes.
  VkSubpassDependency after_blit{};
  after_blit.srcSubpass = VK_SUBPASS_EXTERNAL;
  after_blit.dstSubpass = 0;
  after_blit.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  after_blit.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  after_blit.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_blit.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  // The overlay's writes and the change to PRESENT_SRC -> a window
  // screenshot's copy (present itself waits on the frame's semaphore).
  VkSubpassDependency before_copy{};
  before_copy.srcSubpass = 0;
  before_copy.dstSubpass = VK_SUBPASS_EXTERNAL;
  before_copy.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  before_copy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  before_copy.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  before_copy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkSubpassDependency dependencies[] = {after_blit, before_copy};
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &colour;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return pass;
}

}  // namespace

Swapchain::Swapchain(Context& context, VkPresentModeKHR requested) : context_(context), requested_(requested) {
  CHECK_MSG(context.surface() != VK_NULL_HANDLE, "a swapchain needs a context made with a window surface");
  surface_format_ = choose_format(context);
  format_ = surface_format_.format;
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), format_, &props);
  if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
    throw Error("the device cannot blit into the window's swapchain format");
  present_mode_ = choose_present_mode(context, requested);
  render_pass_ = make_overlay_pass(context.device(), format_);
  context.name_object(uint64_t(render_pass_), VK_OBJECT_TYPE_RENDER_PASS, "overlay render pass");
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(context_.device());
  destroy_images();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  vkDestroyRenderPass(context_.device(), render_pass_, nullptr);
}

void Swapchain::destroy_images() {
  VkDevice device = context_.device();
  for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(device, f, nullptr);
  for (VkImageView v : views_) vkDestroyImageView(device, v, nullptr);
  for (VkSemaphore s : render_finished_) vkDestroySemaphore(device, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  render_finished_.clear();
  images_.clear();
}

bool Swapchain::recreate(VkExtent2D window_extent) {
  VkDevice device = context_.device();
  VK_CHECK(vkDeviceWaitIdle(device));
  destroy_images();
  made_for_ = window_extent;
  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), context_.surface(), &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size
    extent.width = std::clamp(window_extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(window_extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0 || window_extent.width == 0 || window_extent.height == 0) {
    if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    extent_ = {0, 0};
    return false;
  }
  VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if ((caps.supportedUsageFlags & usage) != usage)
    throw Error("the window's swapchain images cannot be blitted to and drawn on");
  // Read back for window screenshots (overlay included) where the surface allows.
  readable_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (readable_) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  min_image_count_ = std::max(caps.minImageCount, 2u);
  uint32_t count = min_image_count_ + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = context_.surface();
  info.minImageCount = count;
  info.imageFormat = surface_format_.format;
  info.imageColorSpace = surface_format_.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = present_mode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VkResult result = vkCreateSwapchainKHR(device, &info, nullptr, &created);
  if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
  VK_CHECK(result);
  swapchain_ = created;
  extent_ = extent;
  context_.name_object(uint64_t(swapchain_), VK_OBJECT_TYPE_SWAPCHAIN_KHR, "window swapchain");

  uint32_t n = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &n, nullptr));
  images_.resize(n);
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &n, images_.data()));
  for (uint32_t i = 0; i < n; ++i) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = images_[i];
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format_;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    views_.push_back(VK_NULL_HANDLE);
    VK_CHECK(vkCreateImageView(device, &view, nullptr, &views_.back()));
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = render_pass_;
    fb.attachmentCount = 1;
    fb.pAttachments = &views_.back();
    fb.width = extent.width;
    fb.height = extent.height;
    fb.layers = 1;
    framebuffers_.push_back(VK_NULL_HANDLE);
    VK_CHECK(vkCreateFramebuffer(device, &fb, nullptr, &framebuffers_.back()));
    VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    render_finished_.push_back(VK_NULL_HANDLE);
    VK_CHECK(vkCreateSemaphore(device, &sem, nullptr, &render_finished_.back()));
    std::string name = "swapchain image " + std::to_string(i);
    context_.name_object(uint64_t(images_[i]), VK_OBJECT_TYPE_IMAGE, name);
    context_.name_object(uint64_t(render_finished_[i]), VK_OBJECT_TYPE_SEMAPHORE, name + " render finished");
  }
  return true;
}

}  // namespace vkrt::view
