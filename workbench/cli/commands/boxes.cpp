// sketchbench boxes: Sketch-to-Box (thesis chapter 5). infer: the 3D box of
// a sketched 2D box (5.3.1); pose and align: boxes along a line of action or
// a spline (5.3.1.7-8); connect: chains of adjacent boxes; muscle: OBB-tree
// retrieval and cage fitting of a muscle (5.3.2.1); sculpt: the sketch
// sculpting operations on a box or a closed mesh (5.3.2.2).
#include <filesystem>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_io.h"
#include "algorithms/boxes/box_parts.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "workbench/project/project.h"
#include "algorithms/core/timer.h"
#include "datasets/makehuman.h"
#include "datasets/muscles.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/mesh_io.h"

namespace fs = std::filesystem;

namespace sb::cli {
namespace {

class BoxesCommand final : public Subcommand {
public:
  explicit BoxesCommand(CLI::App& app) : Subcommand(app.add_subcommand("boxes", "Sketch-to-Box (thesis chapter 5)")) {
    cBoxInfer = sub_->add_subcommand("infer", "the 3D box of a sketched 2D box (orthographic, thesis 5.3.1)");
    auto* cornersOpt = cBoxInfer->add_option("--corners", boxCorners, "{\"corners\": {\"A\": [x, y], ...}} in view pixels (Fig. 69 labels)");
    auto* strokesOpt = cBoxInfer->add_option("--strokes", boxStrokes,
                                             "or the box drawn as its edges: a sketch JSON (all its strokes) or {\"points\": [[x, y], ...]}, view pixels");
    cornersOpt->excludes(strokesOpt);
    strokesOpt->excludes(cornersOpt);
    strokeOptions_ = std::make_unique<SchemaOptions<sb::BoxStrokeParams>>(cBoxInfer, sb::boxStrokeSchema(), "", std::set<std::string>{},
                                                                          "Strokes");
    cBoxInfer->add_flag("--fit", boxFit, "also fit a cuboid to all corners by least squares (noisy sketches)");
    cBoxInfer->add_option("--out", boxOut, "write the JSON here instead of stdout");
    cBoxPose = sub_->add_subcommand("pose", "pose a project's boxes along a line of action (thesis 5.3.1.8): the chain of connected boxes between the stroke's ends (all, in order, when none is connected)");
    cBoxPose->add_option("--project", posePro, "project file with boxes")->required();
    cBoxPose->add_option("--stroke", poseStroke, "the stroke: a sketch JSON (its last stroke) or {\"points\": [[x, y], ...]}, view pixels")->required();
    cBoxPose->add_option("--out", poseOut, "the posed project (atomic)")->required();
    cBoxPose->add_option("--view", poseView, "the view the stroke is drawn in")->check(CLI::IsMember({"front", "side", "top"}));
    cBoxMuscle = sub_->add_subcommand("muscle", "retrieve a muscle for a sketched box and fit it in by cage deformation (thesis 5.3.2.1)");
    auto* musCornersOpt = cBoxMuscle->add_option("--corners", musCorners, "the box's corners, as for boxes infer");
    auto* musProjectOpt = cBoxMuscle->add_option("--project", musProject, "or a project: fit the best muscle into its box --target");
    musCornersOpt->excludes(musProjectOpt);
    cBoxMuscle->add_option("--target", musTarget, "with --project: the box (index from 0)");
    cBoxMuscle->add_option("--project-out", musProjectOut, "with --project: the project with the muscle fitted (atomic)");
    cBoxMuscle->add_option("--makehuman", musMakeHuman,
                           "a MakeHuman hm08 folder: the database's muscles fitted to its body regions (default: procedural)");
    cBoxMuscle->add_option("--group", musGroup, "only this muscle group (deltoid, biceps, ...)");
    cBoxMuscle->add_option("--top", musTop, "how many matches to list")->check(CLI::Range(1, 39));
    cBoxMuscle->add_option("--out", musOut, "write the best match, fitted into the box, here (obj, ply, stl, off, vtp)");
    cBoxSculpt = sub_->add_subcommand("sculpt", "sculpt a box of a project, or a closed mesh in the view frame (thesis 5.3.2.2)");
    auto* scMeshOpt = cBoxSculpt->add_option("--mesh", scMesh, "closed mesh, view-frame pixel units (e.g. from boxes muscle)");
    auto* scProjectOpt = cBoxSculpt->add_option("--project", scProject, "project file: sculpt its box --target (written back with --out)");
    scMeshOpt->excludes(scProjectOpt);
    cBoxSculpt->add_option("--target", scTarget, "with --project: the box to sculpt (its index in the project's boxes, from 0)");
    cBoxSculpt->add_option("--op", scOp, "cut | break | join | stretch | bend | extrude")
        ->required()
        ->check(CLI::IsMember({"cut", "break", "join", "stretch", "bend", "extrude"}));
    cBoxSculpt->add_option("--stroke", scStroke,
                           "the stroke (view pixels): a sketch JSON (its last stroke; cut/break with two strokes: the plane through "
                           "both) or {\"points\": [[x, y], ...]}; stretch: from the face to drag along the stretch");
    cBoxSculpt->add_option("--with", scWith, "join: the other piece (a mesh file, or with --project a box index)");
    cBoxSculpt->add_option("--factor", scFactor, "stretch factor (< 1 contracts); with --project 0 = from the stroke");
    cBoxSculpt->add_option("--view", scView, "with --project: the sketch view of the strokes (front, side, top)")
        ->check(CLI::IsMember({"front", "side", "top"}));
    cBoxSculpt->add_option("--out", scOut, "the result (a project with --project); break on a mesh writes OUT and OUT-2")->required();
    cBoxConnect = sub_->add_subcommand("connect", "join a project's adjacent boxes into chains (thesis 5.3.1.8)");
    cBoxConnect->add_option("--project", cnProject, "project file with boxes")->required();
    cBoxConnect->add_option("--tolerance", cnTol, "outlines within this many pixels are adjacent")->check(CLI::NonNegativeNumber);
    cBoxConnect->add_option("--view", cnView, "the view the outlines are compared in")->check(CLI::IsMember({"front", "side", "top"}));
    cBoxConnect->add_option("--out", cnOut, "the connected project (atomic)")->required();
    cBoxAlign = sub_->add_subcommand("align", "align boxes to a spline drawn in an orthographic view (thesis 5.3.1.7)");
    cBoxAlign->add_option("--project", alProject, "project file with boxes")->required();
    cBoxAlign->add_option("--parts", alParts, "the boxes to align, a chain in order (indices from 0)")->required()->delimiter(',');
    cBoxAlign->add_option("--stroke", alStroke, "the spline's stroke, view pixels (as for boxes pose)")->required();
    cBoxAlign->add_option("--view", alView, "the view the stroke is drawn in")->check(CLI::IsMember({"front", "side", "top"}));
    cBoxAlign->add_option("--out", alOut, "the aligned project (atomic)")->required();
    sub_->require_subcommand(1);
  }

  int run(const RunContext&) override {
      if (*cBoxInfer && !boxStrokes.empty()) {
        const std::vector<sb::Polyline2> strokes = readStrokesFile(boxStrokes);
        sb::Timer t;
        sb::BoxStrokeParams params;
        strokeOptions_->apply(params);
        const sb::BoxFromStrokes b = sb::boxFromStrokes(strokes, params);
        nlohmann::json j = sb::toJson(b);
        j["us"] = t.milliseconds() * 1e3;
        j["strokes"] = strokes.size();
        emit(ojson::parse(j.dump()), boxOut);
        return 0;
      }
      if (*cBoxInfer) {
        if (boxCorners.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes infer needs --corners or --strokes");
        const auto corners = sb::loadBoxCorners(boxCorners);
        sb::Timer t;
        const sb::BoxInference b = sb::inferBox(corners);
        nlohmann::json j = sb::toJson(b);
        j["us"] = t.milliseconds() * 1e3;
        if (boxFit) j["fit"] = sb::toJson(sb::fitBox(corners, b.answer));
        emit(ojson::parse(j.dump()), boxOut);
        return 0;
      }
      if (*cBoxMuscle && !musProject.empty()) {
        if (musProjectOut.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes muscle --project needs --project-out");
        sb::Project p = sb::loadProject(musProject);
        std::vector<sb::BoxPart> parts = sb::partsFromProject(p.boxes);
        if (musTarget < 0 || musTarget >= static_cast<int>(parts.size()))
          throw sb::Error(sb::ErrorCode::InvalidArgument, "--target " + std::to_string(musTarget) + " is not a box of " + musProject + " (" +
                                                              std::to_string(parts.size()) + " boxes)");
        sb::BoxPart& part = parts[static_cast<std::size_t>(musTarget)];
        const std::vector<sb::MuscleEntry> db = musMakeHuman.empty() ? sb::muscleDatabase() : sb::muscleDatabase(sb::loadMakeHuman(musMakeHuman));
        sb::Timer t;
        const auto matches = sb::retrieveMuscles(db, part.box.lengths, musGroup, musTop);
        if (matches.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no muscle matches");
        const sb::MuscleEntry& e = db[static_cast<std::size_t>(matches.front().entry)];
        part.shape = sb::fitMuscleIntoBox(e, part.box);
        part.muscle = e.name;
        const double ms = t.milliseconds();
        p.boxes = sb::partsToProject(parts);
        sb::saveProject(p, musProjectOut);
        emit({{"out", musProjectOut}, {"target", musTarget}, {"muscle", e.name}, {"distance", matches.front().distance},
              {"triangles", part.shape.faceCount()}, {"ms", ms}},
             "");
        return 0;
      }
      if (*cBoxMuscle) {
        if (musCorners.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes muscle needs --corners or --project");
        const auto corners = sb::loadBoxCorners(musCorners);
        const sb::BoxSolution box = corners.size() >= 6 ? sb::fitBoxFromCorners(corners) : sb::inferBox(corners).answer;
        sb::Timer t;
        const std::vector<sb::MuscleEntry> db = musMakeHuman.empty() ? sb::muscleDatabase() : sb::muscleDatabase(sb::loadMakeHuman(musMakeHuman));
        const double dbMs = t.milliseconds();
        t.restart();
        const auto matches = sb::retrieveMuscles(db, box.lengths, musGroup, musTop);
        const double retrieveMs = t.milliseconds();
        if (matches.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no muscle matches");
        ojson list = ojson::array();
        for (const auto& m : matches)
          list.push_back({{"name", db[static_cast<std::size_t>(m.entry)].name}, {"group", db[static_cast<std::size_t>(m.entry)].group},
                          {"distance", m.distance}});
        ojson out = {{"box_lengths", {box.lengths.x(), box.lengths.y(), box.lengths.z()}}, {"matches", list}, {"database", db.front().source},
                     {"database_ms", dbMs}, {"retrieve_ms", retrieveMs}};
        if (!musOut.empty()) {
          t.restart();
          const sb::TriMesh fitted = sb::fitMuscleIntoBox(db[static_cast<std::size_t>(matches.front().entry)], box);
          out["fit_ms"] = t.milliseconds();
          sb::writeMesh(fitted, musOut);
          out["out"] = musOut;
          out["triangles"] = fitted.faceCount();
        }
        emit(out, "");
        return 0;
      }
      if (*cBoxSculpt && !scProject.empty()) {
        sb::Project p = sb::loadProject(scProject);
        sb::SculptRequest rq;
        rq.op = sb::sculptOpFromName(scOp);
        rq.target = scTarget;
        rq.view = sb::boxViewFromName(scView);
        rq.factor = scFactor;
        if (rq.op == sb::SculptOp::Join) {
          if (scWith.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op join needs --with (the other box's index)");
          try {
            rq.other = std::stoi(scWith);
          } catch (const std::exception&) {
            throw sb::Error(sb::ErrorCode::InvalidArgument, "--with " + scWith + ": with --project, a box index");
          }
        } else {
          if (scStroke.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op " + scOp + " needs --stroke");
          const std::vector<sb::Polyline2> strokes = readStrokesFile(scStroke);
          rq.stroke = strokes.back();
          if ((rq.op == sb::SculptOp::Cut || rq.op == sb::SculptOp::Break) && strokes.size() >= 2) {
            rq.stroke = strokes[strokes.size() - 2];
            rq.second = strokes.back();
          }
        }
        sb::Timer t;
        const sb::SculptOutcome o = sb::sculptParts(sb::partsFromProject(p.boxes), rq);
        const double ms = t.milliseconds();
        p.boxes = sb::partsToProject(o.parts);
        sb::saveProject(p, scOut);
        emit({{"op", scOp}, {"target", scTarget}, {"boxes", o.parts.size()}, {"volume_before", o.volumeBefore},
              {"volume_after", o.volumeAfter}, {"summary", o.summary}, {"ms", ms}, {"out", scOut}},
             "");
        return 0;
      }
      if (*cBoxSculpt) {
        if (scMesh.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes sculpt needs --mesh or --project");
        const sb::TriMesh mesh = sb::readMesh(meshPath(scMesh));
        if (scOp != "join" && scStroke.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op " + scOp + " needs --stroke");
        const std::vector<sb::Polyline2> strokes = scStroke.empty() ? std::vector<sb::Polyline2>{} : readStrokesFile(scStroke);
        const sb::Polyline2 stroke = strokes.empty() ? sb::Polyline2{} : strokes.back();
        sb::Timer t;
        ojson out = {{"op", scOp}, {"in_triangles", mesh.faceCount()}, {"in_volume", sb::meshVolume(mesh)}};
        if (scOp == "join") {
          if (scWith.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op join needs --with (the other piece)");
          const sb::TriMesh r = sb::joinMeshes(mesh, sb::readMesh(meshPath(scWith)));
          sb::writeMesh(r, scOut);
          out["volume"] = sb::meshVolume(r);
        } else if (scOp == "bend" || scOp == "extrude") {
          sb::TriMesh r;
          if (scOp == "bend") {
            const sb::BendResult b = sb::bendMesh(mesh, stroke);
            r = b.mesh;
            out["pieces"] = b.pieces;
            out["joint_angles_deg"] = b.jointAnglesDeg;
          } else {
            const sb::ExtrudeResult e = sb::extrudeFace(mesh, stroke);
            r = e.mesh;
            out["face_area"] = e.faceArea;
            out["displacement"] = {e.displacement.x(), e.displacement.y(), e.displacement.z()};
          }
          sb::writeMesh(r, scOut);
          out["volume"] = sb::meshVolume(r);
        } else if (scOp == "stretch") {
          if (stroke.size() < 2) throw sb::Error(sb::ErrorCode::InvalidSketch, scStroke + ": the stroke needs two points");
          const Eigen::Vector2d d = stroke.points.back() - stroke.points.front();
          const sb::TriMesh r = sb::stretchMesh(mesh, Eigen::Vector3d(d.x(), -d.y(), 0.0), scFactor > 0 ? scFactor : 1.25);
          sb::writeMesh(r, scOut);
          out["volume"] = sb::meshVolume(r);
        } else {
          const sb::CutPlane plane = strokes.size() >= 2 ? sb::cutPlaneFromTwoStrokes(mesh, strokes[strokes.size() - 2], stroke)
                                                         : sb::cutPlaneFromStroke(mesh, stroke);
          if (scOp == "cut") {
            const sb::TriMesh r = sb::cutMesh(mesh, plane);
            sb::writeMesh(r, scOut);
            out["volume"] = sb::meshVolume(r);
          } else {
            const auto [a, b] = sb::breakMesh(mesh, plane);
            const fs::path o(scOut);
            const std::string second = (o.parent_path() / (o.stem().string() + "-2" + o.extension().string())).string();
            sb::writeMesh(a, scOut);
            sb::writeMesh(b, second);
            out["volume"] = sb::meshVolume(a);
            out["volume_2"] = sb::meshVolume(b);
            out["out_2"] = second;
          }
          out["plane"] = {{"point", {plane.point.x(), plane.point.y(), plane.point.z()}},
                          {"normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}}};
        }
        out["ms"] = t.milliseconds();
        out["out"] = scOut;
        emit(out, "");
        return 0;
      }
      if (*cBoxPose || *cBoxAlign) {
        const bool pose = cBoxPose->parsed();
        const std::string projectPath = pose ? posePro : alProject;
        sb::Project p = sb::loadProject(projectPath);
        if (p.boxes.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, projectPath + ": the project has no boxes to pose");
        const sb::Polyline2 stroke = readStrokeFile(pose ? poseStroke : alStroke);
        const sb::BoxView view = sb::boxViewFromName(pose ? poseView : alView);
        sb::Timer t;
        const sb::PoseOutcome o = pose ? sb::poseParts(sb::partsFromProject(p.boxes), stroke, view)
                                       : sb::alignPartsToSpline(sb::partsFromProject(p.boxes), alParts, stroke, view);
        const double ms = t.milliseconds();
        p.boxes = sb::partsToProject(o.parts);
        sb::saveProject(p, pose ? poseOut : alOut);
        emit({{"out", pose ? poseOut : alOut}, {"boxes", o.parts.size()}, {"chain", o.chain}, {"followers", o.followers},
              {"fit_err_px", o.fit.fitErrorPx}, {"iterations", o.fit.iterations}, {"ms", ms}},
             "");
        return 0;
      }
      if (*cBoxConnect) {
        sb::Project p = sb::loadProject(cnProject);
        std::vector<sb::BoxPart> parts = sb::partsFromProject(p.boxes);
        sb::ConnectParams cp;
        cp.tolerancePx = cnTol;
        const int n = sb::connectParts(parts, sb::boxViewFromName(cnView), cp);
        ojson parents = ojson::array();
        for (const auto& part : parts) parents.push_back(part.parent);
        p.boxes = sb::partsToProject(parts);
        sb::saveProject(p, cnOut);
        emit({{"out", cnOut}, {"boxes", parts.size()}, {"connections", n}, {"parents", parents}}, "");
        return 0;
      }
    throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes: name a subcommand (see sketchbench boxes --help)");
  }

private:
  CLI::App *cBoxInfer = nullptr, *cBoxPose = nullptr, *cBoxMuscle = nullptr, *cBoxSculpt = nullptr, *cBoxConnect = nullptr,
           *cBoxAlign = nullptr;
  std::string boxCorners, boxStrokes, boxOut;
  std::unique_ptr<SchemaOptions<sb::BoxStrokeParams>> strokeOptions_;
  bool boxFit = false;
  std::string posePro, poseStroke, poseOut;
  std::string poseView = "front";
  std::string musCorners, musGroup, musOut;
  int musTop = 5;
  std::string musProject, musProjectOut;
  int musTarget = -1;
  std::string musMakeHuman;
  std::string scMesh, scOp, scStroke, scOut, scProject, scView = "front";
  double scFactor = 0;
  std::string scWith;
  int scTarget = -1;
  std::string cnProject, cnOut, cnView = "front";
  double cnTol = 6.0;
  std::string alProject, alStroke, alOut, alView = "side";
  std::vector<int> alParts;
};

} // namespace

std::unique_ptr<Command> makeBoxesCommand(CLI::App& app) { return std::make_unique<BoxesCommand>(app); }

} // namespace sb::cli
