#pragma once
// `solvo sweep --launcher slurm`: an sbatch job-array script, one member per array task
// (each task runs `solvo sweep member FOLDER` as the local pool does), submitted with
// `sbatch --parsable`. The solvo binary and the sweep folder must be on a file system that
// the compute nodes share.
#include <string>
#include <vector>

#include "sweep_study.hpp"

namespace solvo::app {

/// The full path of `program` found in PATH; empty if it is not there.
std::string find_in_path(const std::string& program);

/// The script's text: SBATCH directives from `resources` (partition, time limit, CPUs,
/// GPUs), the member folders as a bash array indexed by SLURM_ARRAY_TASK_ID.
std::string slurm_script(const std::string& name, const std::string& dir,
                         const std::vector<std::string>& folders, const StudyResources& resources,
                         int threads, const std::string& exe);

/// Runs `sbatch --parsable SCRIPT` and returns the job id; throws Error with sbatch's
/// message when it fails.
std::string submit_slurm(const std::string& sbatch, const std::string& script);

}  // namespace solvo::app
