#include "surround/datasets/write_drive.hpp"

namespace surround::datasets {

Result<DriveCounts> write_drive(const drive::Drive& d, const std::string& directory) {
  auto writer = drive::DriveWriter::create(directory, d.info, d.camera);
  if (!writer.ok()) return writer.status();
  const std::string at = directory + ": ";
  DriveCounts n;
  for (const CanSample& c : d.can) {
    if (Status s = (*writer)->add_can(c); !s.ok()) return s.with_context(at);
    ++n.can;
  }
  for (const ObjectScan& scan : d.scans) {
    if (Status s = (*writer)->add_scan(scan); !s.ok()) return s.with_context(at);
    ++n.scans;
    n.objects += scan.objects.size();
  }
  for (const drive::GroundTruthFrame& g : d.ground_truth) {
    if (Status s = (*writer)->add_ground_truth(g); !s.ok()) return s.with_context(at);
    ++n.ground_truth;
  }
  if (Status s = (*writer)->close(d.info.duration); !s.ok()) return s.with_context(at);
  return n;
}

}  // namespace surround::datasets
