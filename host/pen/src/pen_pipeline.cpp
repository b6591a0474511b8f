#include "inkshape/host/pen/pen_pipeline.h"

#include "inkshape/host/hid/uclogic_params.h"

namespace inkshape::host {

Expected<ResolvedDevice> resolve_device(const DeviceInfo& device, const std::vector<Quirk>& quirks,
                                        const NormalizerConfig& config) {
  ResolvedDevice r;
  r.config = config;
  const std::vector<const Quirk*> matched = match_quirks(quirks, device);
  const Quirk* layout_quirk = nullptr;
  const Quirk* descriptor_quirk = nullptr;
  for (const Quirk* q : matched) {
    if (q->layout) layout_quirk = q;
    if (q->descriptor) descriptor_quirk = q;
    if (q->uclogic != UclogicInit::none) r.uclogic = q->uclogic;
    if (q->in_range_mode) r.in_range_mode = q->in_range_mode;
  }
  if (layout_quirk) {
    r.layout.application = layout_quirk->layout->source;
    r.layout.reports.push_back(*layout_quirk->layout);
  } else {
    const std::vector<std::uint8_t>& bytes =
        descriptor_quirk ? *descriptor_quirk->descriptor : device.report_descriptor;
    if (bytes.empty())
      return make_error("device \"" + device.name +
                        "\" has no report descriptor and no quirk describes its reports; give one with --descriptor");
    auto parsed = parse_report_descriptor(bytes);
    if (!parsed) return parsed.error();
    auto pen = discover_pen(*parsed);
    if (!pen) return pen.error();
    r.layout = std::move(*pen);
  }
  for (const Quirk* q : matched) {
    apply_layout_quirk(*q, r.layout);
    apply_normalizer_quirk(*q, r.config);
    r.quirks_applied.push_back(q->name + " (" + q->origin + ")");
  }
  // The ranges a UC-Logic tablet reported at initialization beat the quirk's estimates. An
  // answer that is not parameters (a name string) leaves the quirk's ranges and says so.
  if (r.uclogic != UclogicInit::none && !device.vendor_params.empty()) {
    if (auto params = parse_uclogic_params(device.vendor_params, r.uclogic)) {
      apply_uclogic_params(*params, r.layout);
      r.quirks_applied.push_back("uclogic parameters from the tablet: X 0.." + std::to_string(params->x_max) +
                                 ", Y 0.." + std::to_string(params->y_max) + ", pressure 0.." +
                                 std::to_string(params->pressure_max));
    } else {
      r.quirks_applied.push_back("uclogic parameters ignored: " + params.error().message);
    }
  }
  return r;
}

Expected<PenPipeline> PenPipeline::create(const DeviceInfo& device, const std::vector<Quirk>& quirks,
                                          const NormalizerConfig& config) {
  auto r = resolve_device(device, quirks, config);
  if (!r) return r.error();
  return from_resolved(std::move(*r));
}

PenPipeline PenPipeline::from_resolved(ResolvedDevice r) {
  return PenPipeline(std::move(r.layout), r.config, std::move(r.quirks_applied), r.in_range_mode);
}

PenPipeline::PenPipeline(PenLayout layout, const NormalizerConfig& config, std::vector<std::string> applied,
                         std::optional<InRangeMode> in_range_mode)
    : decoder_(std::move(layout)),
      proximity_(in_range_mode),
      normalizer_(decoder_.layout(), config),
      quirks_applied_(std::move(applied)) {}

Expected<void> PenPipeline::feed(std::span<const std::uint8_t> report, double t, std::vector<StrokeEvent>& out) {
  ++stats_.reports;
  auto decoded = decoder_.decode(report);
  if (!decoded) {
    ++stats_.bad_reports;
    return decoded.error();
  }
  if (!*decoded) {
    ++stats_.other_reports;
    return Ok{};
  }
  ++stats_.pen_reports;
  DecodedPenReport& pen = **decoded;
  proximity_.apply(pen);
  builder_.feed(normalizer_.normalize(pen, t), out);
  return Ok{};
}

}  // namespace inkshape::host
