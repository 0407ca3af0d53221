/* LIGGGHTS' PairGranProxy (the class behind `pair_style gran`), declared for the paper kernel
   (pair_gran_paper.h).

   Debian's liggghts-dev installs pair_gran_proxy.h, but it cannot be compiled: through
   granular_pair_style.h and utils.h it includes contact_model_constants.h, which includes the
   style_*_model.h headers of the LIGGGHTS build tree that the package does not ship. This is the
   same class as in libliggghts.so: PairGran plus one pointer, and the same virtual functions in
   the same order (the one it adds, get_history_offset, takes the next slot of the table), so that
   a class derived from it here has the library's layout. A mismatch would not pass unseen: the
   library's methods write `impl`, and the members of our class follow it, so the bit-for-bit tests
   of tests/integration/test_pair_gran_paper.cpp would break. */
#ifndef RFB_PAIR_GRAN_PROXY_DECL_H
#define RFB_PAIR_GRAN_PROXY_DECL_H

#include <string>

#include "pair_gran.h"

namespace LIGGGHTS {
namespace PairStyles {
class IGranularPairStyle;
}
}  // namespace LIGGGHTS

namespace LAMMPS_NS {

class PairGranProxy : public PairGran {
  LIGGGHTS::PairStyles::IGranularPairStyle *impl;

 public:
  PairGranProxy(LAMMPS *lmp);
  virtual ~PairGranProxy();

  virtual void settings(int nargs, char **args);
  virtual void init_granular();
  virtual void write_restart_settings(FILE *fp);
  virtual void read_restart_settings(FILE *fp, const int major, const int minor);
  virtual void compute_force(int eflag, int vflag, int addflag);

  virtual int get_history_offset(const std::string hname);
  virtual double stressStrainExponent();
  virtual bool contact_match(const std::string mtype, const std::string model);

  virtual int64_t hashcode();
};

}  // namespace LAMMPS_NS

#endif
