#pragma once
/// The pipeline's report: one self-contained HTML file (report/html_report.h; opens offline,
/// figures inline) with the SVG figures beside it in figures/, rendered by gnuplot
/// (report/figure.h). Contents, in order: the verdict and every failed limit; the data
/// check of each maneuver; the per-alpha-bin estimates of every totals column with their
/// error bars, the fitted curve and (synthetic campaigns) the truth; the candidate's tail
/// section data, 3-D tail tables, downwash and wing-body tables; measured against simulated
/// histories of every validation maneuver with its fit metrics; truth recovery; the real
/// NASA maneuvers' output-error fits; the stepwise-regression logs of every bin.

#include <filesystem>
#include <string>

#include "workflows/pipeline_campaign.h"
#include "workflows/pipeline_run.h"

namespace tailsim::workflows {

/// Writes `folder`/report.html and `folder`/figures/*.svg (replacing an older report);
/// `publication` is one line on what was published. Returns the HTML path. Throws
/// std::runtime_error when gnuplot is missing or fails (naming the figure).
std::filesystem::path write_pipeline_report(const PipelineCampaign& campaign,
                                            const PipelineResult& result,
                                            const std::string& publication,
                                            const std::filesystem::path& folder,
                                            unsigned threads = 0);

}  // namespace tailsim::workflows
