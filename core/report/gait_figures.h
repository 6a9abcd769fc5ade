#pragma once
// The report's figures (after Komura et al., Figs. 4-7) built from one or two GaitResults:
// plain Figure descriptions (core/report/plots.h) that PLplot draws to PNG, SVG or the
// video's plot strip.
#include <string>
#include <vector>

#include "core/gait/gait_result.h"
#include "core/gait/gait_roles.h"
#include "core/report/plots.h"

namespace gaitapp {

/// The gaits a figure compares: normal, and optionally the pathological one.
struct GaitPair {
  const GaitResult* normal = nullptr;        // required
  const GaitResult* pathological = nullptr;  // may be null: the normal gait alone
  std::vector<MusclePanel> panels;           // Fig. 6's groups (empty: supportLegGroups(*normal))
  std::string normalLabel = "normal";
  std::string pathologicalLabel = "weakened";
};

/// Colours and styles: normal = dark blue solid, pathological = red dashed (the paper's
/// "dark line" / "dashed line").
extern const Rgba kNormalColor, kPathologicalColor;

/// Fig. 4: top view (x forward, -z = left up) of the COG and planned ZMP paths over two
/// cycles with the footprints, one panel per gait.
Figure cogZmpFigure(const GaitPair& gaits);
/// Fig. 5a: angular momentum about the anterior (x) axis vs % of cycle.
Figure angularMomentumFigure(const GaitPair& gaits);
/// Fig. 6: summed forces of the support-leg groups (gaits.panels, else the eight of
/// supportLegGroups()) vs % of cycle, 4 x 2 panels.
Figure supportLegForcesFigure(const GaitPair& gaits);
/// Fig. 7, following the study: the weakened group's right-leg force (weaknessSignature;
/// GMED, glut_med1..3_r, without a weakness) and the group's signature quantities (trunk tilt
/// and hip abduction moment for the hip abductors, ...), normal vs weak.
Figure weakenedGroupFigure(const GaitPair& gaits, const std::vector<std::string>& weakMuscles);
/// Trunk lateral tilt (thoraxTilt, deg) vs % of cycle.
Figure trunkTiltFigure(const GaitPair& gaits);

/// The video's plot strip: frontal angular momentum, the summed force of `weakMuscles`
/// (GMED when empty), trunk tilt; three panels in a row, x = % of cycle. Series 0 of each
/// panel is the normal gait, series 1 the pathological one.
Figure videoPanelsFigure(const GaitPair& gaits, const std::vector<std::string>& weakMuscles);

/// A figure of the report with its file stem and caption.
struct ReportFigure {
  std::string stem;     // file name without extension, e.g. "fig4_cog_zmp"
  std::string caption;  // one line for index.html
  Figure figure;
  int width = 900, height = 560;  // PNG pixels / SVG points
  double textScale = 1.0;         // PLplot character height factor
};
/// Every figure of the report, in the order of the paper; `weakMuscles` (model names, may be
/// empty) choose Fig. 7's group and caption.
std::vector<ReportFigure> reportFigures(const GaitPair& gaits, const std::vector<std::string>& weakMuscles = {});

}  // namespace gaitapp
