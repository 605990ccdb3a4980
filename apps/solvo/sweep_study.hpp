#pragma once
// Study files for `solvo sweep` (docs/batch.md): a base scene, parameter axes that become
// --set overrides of it, the measures to record and the resources to run on. read_study()
// checks the whole file, expands the axes into members and loads every member's scene
// through the scene loader, so that a bad key is reported at its line in the study with the
// nearest valid key; nothing is written before that.
#include <string>
#include <vector>

#include "solvo/parameters.hpp"

namespace solvo::app {

/// One axis: a scene key and its values (each a YAML text given to the scene as --set).
struct StudyAxis {
  std::string key;       ///< dotted scene key, as --set takes it
  std::string name;      ///< results column; default the key
  std::string link;      ///< axes with the same non-empty link vary together
  std::string location;  ///< "study.yaml:LINE:COL" of the axis
  std::vector<std::string> values;
  std::vector<std::string> labels;  ///< what the results and folder names show; default values
};

struct StudyMember {
  int index = 0;
  std::string folder;             ///< below DIR/members
  std::vector<std::string> sets;  ///< "key=value" for the scene loader
  std::vector<std::pair<std::string, std::string>> parameters;  ///< column, label
};

struct StudyMeasures {
  double fraction = 0.01;           ///< p of T_p
  std::string log = "dissolution";  ///< the dissolution plugin's log name (NAME.csv)
  std::vector<double> remaining_at;
  bool surface_area = true;
};

struct StudyResources {
  std::string launcher = "local";
  int jobs = 1;
  int threads = 0;  ///< per member; 0: cores / jobs
  int cores = 0;    ///< 0: the machine's
  std::string partition, time_limit = "01:00:00";
  int cpus_per_task = 0;  ///< 0: threads
  int gpus = 0;
};

struct Study {
  std::string path;    ///< the study file as given
  std::string text;    ///< its contents
  std::string name;    ///< default the file's stem
  std::string scene;   ///< base scene, absolute
  std::string folder;  ///< the sweep folder, absolute or relative to the working directory
  std::vector<StudyAxis> axes;
  StudyMeasures measures;
  StudyResources resources;
  std::vector<StudyMember> members;
};

/// Schemas of the study file's sections (docs/batch.md's reference is generated from them).
const Schema& study_schema();
const Schema& study_axis_schema();
const Schema& study_measures_schema();
const Schema& study_resources_schema();

/// Reads and checks `path`; throws InputError with every problem. `check_scenes` false skips
/// loading each member's scene (solvo sweep collect, which only needs the members).
Study read_study(const std::string& path, bool check_scenes = true);

}  // namespace solvo::app
