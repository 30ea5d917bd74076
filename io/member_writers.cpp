#include "io/member_writers.hpp"

#include "mesher/errors.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tethys::io {

namespace {

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::ofstream open(const std::filesystem::path& file, bool append, const char* header) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  const bool keep = append && std::filesystem::exists(file);
  std::ofstream out(file, keep ? std::ios::app : std::ios::out | std::ios::trunc);
  if (!out) throw InputError("cannot write " + file.string());
  if (!keep) out << header << '\n';
  return out;
}

void flush(std::ofstream& out, const std::filesystem::path& file) {
  out.flush();
  if (!out) throw std::runtime_error("writing " + file.string() + " failed");
}

/// "0", "22.5", "-45": the heading as written in file names.
std::string heading_name(double deg) {
  std::string s = num(deg);
  for (char& c : s) {
    if (c == '.') c = 'p';
  }
  return s;
}

}  // namespace

MemberWriter::MemberWriter(const std::filesystem::path& dir, const std::vector<double>& heading_deg, bool append)
    : dir_(dir), heading_deg_(heading_deg) {
  a_ = open(dir / "members_A.csv", append, "omega,member,i,j,added_mass");
  b_ = open(dir / "members_B.csv", append, "omega,member,i,j,damping");
  x_ = open(dir / "members_X.csv", append, "omega,heading_deg,member,i,re,im");
  morison_ = open(dir / "members_morison.csv", append,
                  "omega,heading_deg,member,segment,xa,ya,za,xb,yb,zb,length,displaced_volume,"
                  "ca_1,ca_2,ca_3,added_mass_per_length_1,added_mass_per_length_2,added_mass_per_length_3,"
                  "damping_per_length_1,damping_per_length_2,damping_per_length_3,"
                  "cm_1_re,cm_1_im,cm_2_re,cm_2_im,cm_3_re,cm_3_im,"
                  "force_per_length_1_re,force_per_length_1_im,force_per_length_2_re,force_per_length_2_im,"
                  "force_per_length_3_re,force_per_length_3_im");
  corrections_ = open(dir / "moment_corrections.csv", append,
                      "omega,member,segment,x,y,z,quantity,index,mx_re,mx_im,my_re,my_im,mz_re,mz_im");
}

std::vector<std::filesystem::path> MemberWriter::paths() const {
  return {dir_ / "members_A.csv", dir_ / "members_B.csv", dir_ / "members_X.csv", dir_ / "members_morison.csv",
          dir_ / "moment_corrections.csv"};
}

void MemberWriter::write(const hybrid::MemberFrequencyShares& shares, const std::vector<hybrid::MorisonForm>& forms,
                         const std::vector<hybrid::MomentCorrection>& corrections) {
  const std::string w = num(shares.omega);
  const hybrid::MemberFrequencyShares members = hybrid::per_member(shares);
  for (const hybrid::MemberShare& m : members.groups) {
    const std::string id = std::to_string(m.member);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const std::string ij = "," + std::to_string(i + 1) + "," + std::to_string(j + 1) + ",";
        a_ << w << ',' << id << ij << num(m.added_mass(i, j)) << '\n';
        b_ << w << ',' << id << ij << num(m.radiation_damping(i, j)) << '\n';
      }
    }
    for (std::size_t b = 0; b < m.excitation.size(); ++b) {
      for (int i = 0; i < 6; ++i) {
        x_ << w << ',' << num(heading_deg_.at(b)) << ',' << id << ',' << i + 1 << ',' << num(m.excitation[b](i).real())
           << ',' << num(m.excitation[b](i).imag()) << '\n';
      }
    }
  }
  for (const hybrid::MorisonForm& f : forms) {
    for (std::size_t b = 0; b < f.cm.size(); ++b) {
      morison_ << w << ',' << num(heading_deg_.at(b)) << ',' << f.member << ',' << f.segment;
      for (const Vec3* p : {&f.a, &f.b}) morison_ << ',' << num(p->x()) << ',' << num(p->y()) << ',' << num(p->z());
      morison_ << ',' << num(f.length) << ',' << num(f.displaced_volume);
      for (int k = 0; k < 3; ++k) morison_ << ',' << num(f.ca(k));
      for (int k = 0; k < 3; ++k) morison_ << ',' << num(f.added_mass_per_length(k, k));
      for (int k = 0; k < 3; ++k) morison_ << ',' << num(f.damping_per_length(k, k));
      for (int k = 0; k < 3; ++k) morison_ << ',' << num(f.cm[b](k).real()) << ',' << num(f.cm[b](k).imag());
      for (int k = 0; k < 3; ++k) {
        morison_ << ',' << num(f.force_per_length[b](k).real()) << ',' << num(f.force_per_length[b](k).imag());
      }
      morison_ << '\n';
    }
  }
  for (const hybrid::MomentCorrection& c : corrections) {
    const std::string head = w + "," + std::to_string(c.member) + "," + std::to_string(c.segment) + "," +
                             num(c.point.x()) + "," + num(c.point.y()) + "," + num(c.point.z()) + ",";
    for (int j = 0; j < 6; ++j) {
      corrections_ << head << "added_mass," << j + 1;
      for (int k = 0; k < 3; ++k) corrections_ << ',' << num(c.added_mass(k, j)) << ",0";
      corrections_ << '\n' << head << "damping," << j + 1;
      for (int k = 0; k < 3; ++k) corrections_ << ',' << num(c.radiation_damping(k, j)) << ",0";
      corrections_ << '\n';
    }
    for (std::size_t b = 0; b < c.excitation.size(); ++b) {
      corrections_ << head << "excitation," << num(heading_deg_.at(b));
      for (int k = 0; k < 3; ++k) corrections_ << ',' << num(c.excitation[b](k).real()) << ',' << num(c.excitation[b](k).imag());
      corrections_ << '\n';
    }
  }
  const auto files = paths();
  flush(a_, files[0]);
  flush(b_, files[1]);
  flush(x_, files[2]);
  flush(morison_, files[3]);
  flush(corrections_, files[4]);
}

void write_member_loads(const std::filesystem::path& dir, const std::vector<std::vector<hybrid::FrequencyLoads>>& loads,
                        const std::vector<double>& heading_deg) {
  const auto complex3 = [](std::ofstream& out, const hybrid::Vec3c& v) {
    for (int k = 0; k < 3; ++k) out << ',' << num(v(k).real()) << ',' << num(v(k).imag());
  };
  // Hydrodynamic columns, then the rigid-body inertia of the member's own mass (zero without
  // mass_per_length or motions); a frame program adds the two for the total load.
  const char* columns = "fx_re,fx_im,fy_re,fy_im,fz_re,fz_im,mx_re,mx_im,my_re,my_im,mz_re,mz_im,"
                        "inertia_fx_re,inertia_fx_im,inertia_fy_re,inertia_fy_im,inertia_fz_re,inertia_fz_im,"
                        "inertia_mx_re,inertia_mx_im,inertia_my_re,inertia_my_im,inertia_mz_re,inertia_mz_im";
  for (std::size_t b = 0; b < heading_deg.size(); ++b) {
    const std::string stem = "heading_" + heading_name(heading_deg[b]) + ".csv";
    const std::filesystem::path member_file = dir / stem, joint_file = dir / ("joints_" + stem);
    std::ofstream members = open(member_file, false, (std::string("omega,member,x,y,z,") + columns).c_str());
    std::ofstream joints = open(joint_file, false, (std::string("omega,joint,x,y,z,") + columns).c_str());
    for (const auto& frequency : loads) {
      const hybrid::FrequencyLoads& l = frequency.at(b);
      const std::string w = num(l.omega);
      for (const hybrid::MemberLoad& m : l.members) {
        members << w << ',' << m.member << ',' << num(m.point.x()) << ',' << num(m.point.y()) << ',' << num(m.point.z());
        complex3(members, m.force);
        complex3(members, m.moment);
        complex3(members, m.inertia_force);
        complex3(members, m.inertia_moment);
        members << '\n';
      }
      for (const hybrid::JointLoad& j : l.joints) {
        joints << w << ',' << j.joint << ',' << num(j.position.x()) << ',' << num(j.position.y()) << ','
               << num(j.position.z());
        complex3(joints, j.force);
        complex3(joints, j.moment);
        complex3(joints, j.inertia_force);
        complex3(joints, j.inertia_moment);
        joints << '\n';
      }
    }
    flush(members, member_file);
    flush(joints, joint_file);
  }
}

}  // namespace tethys::io
