// The paper's linear spring-dashpot with Coulomb slider (Table 2, eqs. 9-12, 17, 18), read from
// the cases' own files (cases/common/paper_dem.in and contact_law.in, included), against the
// analytic solutions of that law: the DEM benchmarks of Chung & Ooi (2011, Granular Matter
// 13:643-656) that apply to a linear law. Derivations, tolerances and measured values:
// docs/verification-dem.md. With RFB_BENCHMARK_OUT set, the tests also write the points that
// validation/dem_benchmarks.py plots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "liggghts_session.h"
#include "paper_contact.h"

using rfb::Vector3;
using rfbtest::LiggghtsSession;

namespace {

// ---- The law, read back from the variables of the included files (no second copy).
struct Law {
    double kn, kt, e, mass, radius, muPP, muPW, dt;
};

Law lawOf(LiggghtsSession& s)
{
    using rfbtest::variable;
    return {variable(s, "kn"), variable(s, "kt"),   variable(s, "e"),    variable(s, "mp"),
            0.5 * variable(s, "d"), variable(s, "muPP"), variable(s, "muPW"), variable(s, "dt")};
}

Law paperLaw(double restitution = 0.0)
{
    LiggghtsSession session;
    rfbtest::includePaperContactLaw(session, 0.05, restitution);
    return lawOf(session);
}

// ---- Analytic solutions, written here from the equations of the law.
// Normal: m x'' + gamma x' + k x = 0 while the overlap x > 0, x(0) = 0, x'(0) = V. The damping
// ratio follows from e alone (e = exp(-zeta pi / sqrt(1 - zeta^2)), solved for zeta), so that a
// wrong damping formula in paper_dem.in shows as a wrong restitution.
struct DampedContact {
    double w0, zeta, wd;
    DampedContact(double k, double m, double e)
        : w0(std::sqrt(k / m)),
          zeta(-std::log(e) / std::sqrt(M_PI * M_PI + std::log(e) * std::log(e))),
          wd(w0 * std::sqrt(1 - zeta * zeta))
    {
    }
    double duration() const { return M_PI / wd; }  // the overlap is back to 0
    double overlap(double t, double V) const { return V / wd * std::exp(-zeta * w0 * t) * std::sin(wd * t); }
    double overlapRate(double t, double V) const
    {
        return V * std::exp(-zeta * w0 * t) * (std::cos(wd * t) - zeta * w0 / wd * std::sin(wd * t));
    }
    double maximumOverlap(double V) const  // where tan(wd t) = wd / (zeta w0)
    {
        const double root = std::sqrt(1 - zeta * zeta);
        return V / w0 * std::exp(-zeta / root * std::atan(root / zeta));
    }
    // The dashpot makes F_n = k x + gamma x' negative for wd t > pi - 2 asin(zeta); LIGGGHTS'
    // Coulomb limit is mu |F_n|, so the friction impulse of a sliding contact is
    // mu int |F_n| dt = mu m V (1 + e + 2 chi), chi = |x'(t*)| / V - e.
    double attractiveExcess() const
    {
        const double tStar = (M_PI - 2 * std::asin(zeta)) / wd;
        return -overlapRate(tStar, 1.0) - std::exp(-zeta * w0 * duration());
    }
};

// Paper eq. 18 (Mikami): undamped maximum overlap delta/d_p = (pi d_p rho_p / 6 k)^0.5 |V|.
double eq18Overlap(double diameter, double density, double k, double speed)
{
    return std::sqrt(M_PI * diameter * density / (6 * k)) * speed * diameter;
}

// Oblique impact without initial spin; slip = tangential velocity of the contact point,
// beta = -slip_after / slip_before (Walton 1993; the tangential restitution of Chung & Ooi).
// A sphere has I = 2/5 m a^2, so a tangential impulse J changes the slip by 7/2 J / m_n
// (wall: m_n = m; two equal spheres: m_n = m/2, the slip of the pair), and a spin a omega by
// 5/2 J / m per sphere.
// Gross sliding (slip never stops): J = mu m_n V_n (1 + e + 2 chi). Walton's sliding branch
// with LIGGGHTS' |F_n|.
double slidingBeta(double mu, double e, double chi, double tanIncidence)
{
    return -1.0 + 3.5 * mu * (1 + e + 2 * chi) / tanIncidence;
}
// Rebound a omega / V_n of each sphere: 5/2 J/m with J/m = mu (1 + e + 2 chi) (wall), half that
// for a pair.
double slidingSpinFactor(double mu, double e, double chi, bool wall)
{
    return (wall ? 2.5 : 1.25) * mu * (1 + e + 2 * chi);
}
// Sticking throughout: the tangential spring k_t = r k_n on the effective mass 2/7 m_n (r = 2/7
// in paper_dem.in: the normal natural frequency, and the damping ratio 7/2 zeta, since
// gamma_t = gamma_n in contact_law.in); beta is its slip at the end of the normal contact. The
// micro-slip where F_n -> 0 at the end is left out: this law has no closed form there (see
// continuousLaw).
double stickingBeta(const DampedContact& n, double ktOverKn)
{
    const double wt = n.w0 * std::sqrt(3.5 * ktOverKn), zt = n.zeta / std::sqrt(ktOverKn / 3.5);
    const double wdt = wt * std::sqrt(1 - zt * zt), t = n.duration();
    return -std::exp(-zt * wt * t) * (std::cos(wdt * t) - zt / std::sqrt(1 - zt * zt) * std::sin(wdt * t));
}

// Semi-analytic reference for any incidence: the continuous law integrated with 2e4 steps per
// contact (plain explicit steps, the step size halved changes beta by < 1e-4): normal overlap
// from DampedContact (exact), tangential spring s with LIGGGHTS' rule (tangential_model_history.h):
// s += slip dt; if k_t |s| > mu |F_n|, s is cut to mu |F_n| / k_t and the force is -k_t s (no
// dashpot), else -k_t s - gamma_t slip; lever arm a - delta/2 (surface_model_default.h).
struct Outcome {
    double beta, spinFactor;  // spinFactor = a omega_after / V_n of a sphere
};
Outcome continuousLaw(const Law& law, double vn, double vt, bool wall)
{
    const double mn = wall ? law.mass : 0.5 * law.mass, mu = wall ? law.muPW : law.muPP;
    const DampedContact n(law.kn, mn, law.e);
    const double gamma = 2 * n.zeta * std::sqrt(law.kn * mn), a = law.radius;
    const double inertia = 0.4 * law.mass * a * a;
    const int steps = 20000;
    const double h = n.duration() / steps;
    double slip0 = vt, relative = vt, spin = 0.0, s = 0.0;  // pair: relative tangential velocity
    auto slipOf = [&](double lever) { return relative - (wall ? 1.0 : 2.0) * lever * spin; };
    for (int i = 0; i < steps; ++i) {
        const double t = (i + 0.5) * h;
        const double overlap = n.overlap(t, vn);
        const double fn = law.kn * overlap + gamma * n.overlapRate(t, vn);
        const double lever = a - 0.5 * overlap;
        const double slip = slipOf(lever);
        s += slip * h;
        double ft;
        if (law.kt * std::fabs(s) > mu * std::fabs(fn)) {
            s = std::copysign(mu * std::fabs(fn) / law.kt, s);
            ft = -law.kt * s;
        } else {
            ft = -law.kt * s - gamma * slip;
        }
        relative += (wall ? 1.0 : 2.0) * ft / law.mass * h;
        spin += -lever * ft / inertia * h;
    }
    return {-slipOf(a) / slip0, a * spin / vn};
}

// ---- LIGGGHTS runs: the cases' law, a fixed step, no gravity.
struct Rebound {
    double restitution, beta, spinFactor, maximumOverlap, duration;
};

// Sphere on the cylinder wall type (2: mu_PW, m_n = m), tangential x, normal z. `phase` in
// [0, 1): where in a step the contact begins; at the paper's step a contact lasts ~7 steps,
// so the discrete result depends on it.
Rebound wallImpact(double speed, double incidenceDeg, double dtFactor, double restitution = 0.0,
                   double phase = 0.3)
{
    LiggghtsSession session;
    rfbtest::includePaperContactLaw(session, 0.05, restitution);
    const Law law = lawOf(session);
    const double dt = law.dt * dtFactor, theta = incidenceDeg * M_PI / 180;
    const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
    session.command("timestep " + rfbtest::number(dt));
    rfbtest::addPaperParticle(session, 1, {0, 0, law.radius + (2 + phase) * vn * dt}, {vt, 0, -vn});
    session.commands({"fix integrate all nve/sphere",
                      "fix floor all wall/gran model hooke/stiffness tangential history "
                      "primitive type 2 zplane 0.0 absolute_damping on",
                      "run 0"});
    const double contact = DampedContact(law.kn, law.mass, law.e).duration();
    const int steps = static_cast<int>(std::ceil(1.5 * contact / dt)) + 4;
    double lowest = 1.0;
    int touching = 0;
    for (int i = 0; i < steps; ++i) {
        session.command("run 1 pre no post no");
        const double z = session.position(1).z;
        lowest = std::min(lowest, z);
        touching += z < law.radius;
    }
    const Vector3 v = session.velocity(1), w = rfbtest::angularVelocity(session, 1);
    const double slip = v.x - law.radius * w.y;  // contact point at -a z
    return {v.z / vn, vt > 0 ? -slip / vt : 0.0, law.radius * w.y / vn, law.radius - lowest,
            touching * dt};
}

// Two equal spheres (type 1: mu_PP, m_n = m/2), normal x, relative tangential velocity along z;
// aligned along x when they touch.
Rebound pairImpact(double speed, double incidenceDeg, double dtFactor, double phase = 0.3)
{
    LiggghtsSession session;
    rfbtest::includePaperContactLaw(session, 0.05);
    const Law law = lawOf(session);
    const double dt = law.dt * dtFactor, theta = incidenceDeg * M_PI / 180;
    const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
    session.command("timestep " + rfbtest::number(dt));
    const double t0 = (2 + phase) * dt;
    rfbtest::addPaperParticle(session, 1, {-law.radius - 0.5 * vn * t0, 0, -0.5 * vt * t0}, {0.5 * vn, 0, 0.5 * vt});
    rfbtest::addPaperParticle(session, 2, {law.radius + 0.5 * vn * t0, 0, 0.5 * vt * t0}, {-0.5 * vn, 0, -0.5 * vt});
    session.commands({"fix integrate all nve/sphere", "run 0"});
    const double contact = DampedContact(law.kn, 0.5 * law.mass, law.e).duration();
    const int steps = static_cast<int>(std::ceil(1.5 * contact / dt)) + 4;
    double closest = 1.0;
    int touching = 0;
    for (int i = 0; i < steps; ++i) {
        session.command("run 1 pre no post no");
        const double distance = rfb::norm(session.position(2) - session.position(1));
        closest = std::min(closest, distance);
        touching += distance < 2 * law.radius;
    }
    const Vector3 v1 = session.velocity(1), v2 = session.velocity(2);
    const Vector3 w1 = rfbtest::angularVelocity(session, 1), w2 = rfbtest::angularVelocity(session, 2);
    // Contact point of 1 at +a x, of 2 at -a x: slip along z = v1z - v2z - a (w1y + w2y).
    const double slip = v1.z - v2.z - law.radius * (w1.y + w2.y);
    return {(v2.x - v1.x) / vn, vt > 0 ? -slip / vt : 0.0, law.radius * w1.y / vn,
            2 * law.radius - closest, touching * dt};
}

// RFB_BENCHMARK_QUICK (validation/dem_benchmarks.py --quick): a coarser sweep.
bool quick() { return std::getenv("RFB_BENCHMARK_QUICK") != nullptr; }

// Steps per contact in the benchmark runs: fine enough that the law, not the step, is tested.
const double fine = std::getenv("RFB_FINE") ? std::atof(std::getenv("RFB_FINE")) : 1.0 / 20;

}  // namespace

TEST(ContactLaw, parameters_come_from_the_cases_files)
{
    const Law law = paperLaw();
    EXPECT_EQ(law.kn, 5000.0);  // paper Table 2
    EXPECT_NEAR(law.kt / law.kn, 2.0 / 7.0, 1e-15);
    EXPECT_EQ(law.e, 0.9);
    EXPECT_EQ(law.dt, 1.5e-5);
    EXPECT_EQ(paperLaw(0.5).e, 0.5);  // the eOverride of paper_dem.in
}

TEST(ContactLaw, normal_impact_of_equal_spheres_restitution_and_duration_match_damped_oscillator)
{
    // Chung & Ooi test 1 for the linear law: restitution e and contact time pi / w_d, m_n = m/2.
    const Law law = paperLaw();
    const DampedContact analytic(law.kn, 0.5 * law.mass, law.e);
    const Rebound fineRun = pairImpact(1.0, 0.0, fine);
    // measured at dt/20: e 0.9008 (+8e-4; O(dt) from the dashpot force jump at first touch),
    // duration 7.50e-5 s vs 7.538e-5 s (whole steps: one step is dt/20 = 1 % of it)
    EXPECT_NEAR(fineRun.restitution, law.e, 0.002);
    EXPECT_NEAR(fineRun.duration, analytic.duration(), law.dt * fine);
    // At the paper's step the collisions of a bed start at every phase of the step: the mean
    // restitution is e, each one scatters (the step is 1/5 of the contact).
    const int phases = 10;
    double sum = 0.0, lowest = 1.0, highest = 0.0;
    for (int i = 0; i < phases; ++i) {
        const double e = pairImpact(1.0, 0.0, 1.0, (i + 0.5) / phases).restitution;
        sum += e;
        lowest = std::min(lowest, e);
        highest = std::max(highest, e);
    }
    EXPECT_NEAR(sum / phases, law.e, 0.01);  // measured 0.9002 (0.8785 to 0.9391)
    std::printf("[ measured ] pair: e %.5f, duration %.4g s (analytic %.4g s) at dt/20; at dt = %.3g s: "
                "mean e %.4f over %d phases (%.4f to %.4f)\n",
                fineRun.restitution, fineRun.duration, analytic.duration(), law.dt, sum / phases, phases,
                lowest, highest);
}

TEST(ContactLaw, sphere_wall_restitution_matches_input_for_several_e)
{
    // Chung & Ooi test 2: the input e comes out, here through paper_dem.in's eq. 12 damping
    // (m_n = m against a wall) for e overridden with eOverride.
    auto csv = rfbtest::benchmarkCsv("wall_restitution.csv", "e_input,e_fine,e_paper_dt_mean,e_paper_dt_min,e_paper_dt_max");
    std::vector<double> inputs = {0.3, 0.5, 0.7, 0.9, 0.95};
    if (csv) inputs = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.99};
    double worst = 0.0;
    for (double e : inputs) {
        const Rebound r = wallImpact(1.0, 0.0, fine, e);
        worst = std::max(worst, std::fabs(r.restitution - e));
        // measured: worst 0.0013 over the 5 test values, 0.0023 over the 12 of the sweep (e 0.1)
        EXPECT_NEAR(r.restitution, e, 0.004) << "input e " << e;
        if (csv) {
            double sum = 0.0, lowest = 2.0, highest = 0.0;
            const int phases = 10;
            for (int i = 0; i < phases; ++i) {
                const double p = wallImpact(1.0, 0.0, 1.0, e, (i + 0.5) / phases).restitution;
                sum += p;
                lowest = std::min(lowest, p);
                highest = std::max(highest, p);
            }
            *csv << e << "," << r.restitution << "," << sum / phases << "," << lowest << "," << highest << "\n";
        }
    }
    std::printf("[ measured ] sphere-wall at dt/20: worst |e_out - e_in| %.2g over %zu values\n", worst,
                inputs.size());
}

TEST(ContactLaw, maximum_overlap_matches_damped_oscillator_and_stays_below_eq18)
{
    // Paper eq. 18 is the undamped overlap with the particle mass (a wall impact); two equal
    // particles have m_n = m/2, so eq. 18 / sqrt 2. The dashpot lowers the peak a little.
    const Law law = paperLaw();
    const double d = 2 * law.radius, rho = law.mass / (M_PI / 6 * d * d * d);
    auto csv = rfbtest::benchmarkCsv("overlap.csv", "speed,wall_fine,wall_damped,wall_eq18,pair_fine,pair_damped,pair_eq18");
    std::vector<double> speeds = {4.85};  // paper: the 40 G wall speed used with eq. 18
    if (csv) speeds = {0.5, 1.0, 2.0, 3.0, 4.0, 4.85, 6.0};
    for (double speed : speeds) {
        const double eq18 = eq18Overlap(d, rho, law.kn, speed);
        const double wallDamped = DampedContact(law.kn, law.mass, law.e).maximumOverlap(speed);
        const double pairDamped = DampedContact(law.kn, 0.5 * law.mass, law.e).maximumOverlap(speed);
        const Rebound wall = wallImpact(speed, 0.0, fine), pair = pairImpact(speed, 0.0, fine);
        // measured at dt/20 (4.85 m/s): wall 0.0781 vs 0.0781, pair 0.05522 vs 0.05523 (2e-4
        // relative: the sampled peak of a step); 0.2 % leaves room for other speeds
        EXPECT_NEAR(wall.maximumOverlap, wallDamped, 0.002 * wallDamped) << speed << " m/s";
        EXPECT_NEAR(pair.maximumOverlap, pairDamped, 0.002 * pairDamped) << speed << " m/s";
        EXPECT_LT(wall.maximumOverlap, eq18);
        EXPECT_LT(pair.maximumOverlap, eq18 / std::sqrt(2.0));
        if (csv)
            *csv << speed << "," << wall.maximumOverlap / d << "," << wallDamped / d << "," << eq18 / d << ","
                 << pair.maximumOverlap / d << "," << pairDamped / d << "," << eq18 / std::sqrt(2.0) / d << "\n";
        if (speed == 4.85)
            std::printf("[ measured ] delta/d at 4.85 m/s, dt/20: wall %.5f (damped %.5f, eq. 18 %.5f); "
                        "pair %.5f (damped %.5f, eq. 18/sqrt2 %.5f)\n",
                        wall.maximumOverlap / d, wallDamped / d, eq18 / d, pair.maximumOverlap / d,
                        pairDamped / d, eq18 / std::sqrt(2.0) / d);
    }
    // The paper says k = 5000 N/m keeps eq. 18 below 5 % at 4.85 m/s; its own numbers give 8.2 %
    // (docs/design.md#contact-law), below Mikami's 10 % criterion only.
    EXPECT_NEAR(eq18Overlap(d, rho, law.kn, 4.85) / d, 0.0822, 0.0001);
    EXPECT_LT(eq18Overlap(d, rho, law.kn, 4.85) / d, 0.10);
}

namespace {

// One sweep of incidence angles at |V| = `speed`, LIGGGHTS at dt/20 against the continuous-law
// reference and the closed forms; returns the worst deviations in the two regimes.
struct SweepResult {
    double slidingBeta = 0, slidingSpin = 0, stickingBeta = 0, stickingClosedForm = 0, referenceBeta = 0,
           referenceSpin = 0;
};

// The tolerances of both oblique benchmarks (measured values in the tests' comments, ~1.3-2x).
void expectObliqueWithinTolerances(const SweepResult& r)
{
    EXPECT_LT(r.slidingBeta, 0.01);
    EXPECT_LT(r.slidingSpin, 0.02);
    EXPECT_LT(r.stickingBeta, 0.01);
    EXPECT_LT(r.stickingClosedForm, 0.012);
    EXPECT_LT(r.referenceBeta, 0.02);
    EXPECT_LT(r.referenceSpin, 0.02);
}

SweepResult incidenceSweep(bool wall, const std::vector<double>& angles, double speed, const char* csvName)
{
    const Law law = paperLaw();
    const double mu = wall ? law.muPW : law.muPP;
    const DampedContact n(law.kn, wall ? law.mass : 0.5 * law.mass, law.e);
    const double chi = n.attractiveExcess(), betaStick = stickingBeta(n, law.kt / law.kn);
    // Walton's boundary: the slip stops at the end of the contact when beta_sliding = 0.
    const double slidingFrom = std::atan(3.5 * mu * (1 + law.e + 2 * chi)) * 180 / M_PI;
    auto csv = rfbtest::benchmarkCsv(csvName, "incidence_deg,beta_fine,spin_fine,beta_paper_dt,spin_paper_dt,"
                                              "beta_reference,spin_reference,beta_sliding,spin_sliding,beta_sticking");
    SweepResult worst;
    for (double angle : angles) {
        const Rebound r = wall ? wallImpact(speed, angle, fine) : pairImpact(speed, angle, fine);
        const double theta = angle * M_PI / 180;
        const Outcome ref = continuousLaw(law, speed * std::cos(theta), speed * std::sin(theta), wall);
        const double betaSliding = slidingBeta(mu, law.e, chi, std::tan(theta));
        const double spinSliding = slidingSpinFactor(mu, law.e, chi, wall);
        worst.referenceBeta = std::max(worst.referenceBeta, std::fabs(r.beta - ref.beta));
        worst.referenceSpin = std::max(worst.referenceSpin, std::fabs(r.spinFactor / ref.spinFactor - 1));
        if (angle >= slidingFrom + 8) {
            worst.slidingBeta = std::max(worst.slidingBeta, std::fabs(r.beta - betaSliding));
            worst.slidingSpin = std::max(worst.slidingSpin, std::fabs(r.spinFactor / spinSliding - 1));
        }
        if (angle <= 30) {
            worst.stickingBeta = std::max(worst.stickingBeta, std::fabs(r.beta - ref.beta));
            worst.stickingClosedForm = std::max(worst.stickingClosedForm, std::fabs(r.beta - betaStick));
        }
        if (csv) {
            double beta = 0, spin = 0;
            const int phases = quick() ? 2 : 8;
            for (int i = 0; i < phases; ++i) {
                const double p = (i + 0.5) / phases;
                const Rebound q = wall ? wallImpact(speed, angle, 1.0, 0.0, p) : pairImpact(speed, angle, 1.0, p);
                beta += q.beta / phases;
                spin += q.spinFactor / phases;
            }
            *csv << angle << "," << r.beta << "," << r.spinFactor << "," << beta << "," << spin << "," << ref.beta
                 << "," << ref.spinFactor << "," << betaSliding << "," << spinSliding << "," << betaStick << "\n";
        }
    }
    std::printf("[ measured ] %s, |V| = %g m/s, dt/20: sliding (>= %.1f deg) |beta - Walton| %.2g, spin %.2g rel.; "
                "sticking (<= 30 deg) |beta - reference| %.2g, |beta - closed form %.4f| %.2g; "
                "all angles |beta - reference| %.2g, spin %.2g rel.\n",
                wall ? "sphere-wall" : "sphere-sphere", speed, slidingFrom + 8, worst.slidingBeta, worst.slidingSpin,
                worst.stickingBeta, betaStick, worst.stickingClosedForm, worst.referenceBeta,
                worst.referenceSpin);
    return worst;
}

std::vector<double> testAngles(bool csv)
{
    if (!csv) return {5, 15, 30, 50, 60, 75, 80, 85};
    std::vector<double> all;
    for (double a = 2.5; a < 89; a += quick() ? 7.5 : 2.5) all.push_back(a);
    return all;
}

}  // namespace

TEST(ContactLaw, oblique_sphere_wall_impact_matches_walton_sliding_and_sticking_references)
{
    // Chung & Ooi test 3 (|V| constant, incidence 0-90 deg) for the linear law with Coulomb
    // slider: sliding regime against Walton's closed form, sticking regime against the
    // continuous-law reference and the closed-form sticking beta.
    const bool csv = std::getenv("RFB_BENCHMARK_OUT") != nullptr;
    const SweepResult r = incidenceSweep(true, testAngles(csv), 0.2, "oblique_wall.csv");
    // Measured at dt/20 (test angles; full 2.5-deg sweep in brackets): sliding |beta - Walton|
    // 0.0049, spin 0.79 % (the continuous law's first micro-stick, where the dashpot acts, is
    // not resolved by a step); sticking |beta - reference| 0.0032 (0.0046), |beta - closed form|
    // 0.0056 (0.0068): the shear spring starts with a full step of slip, an O(dt) error;
    // all angles |beta - reference| 0.004 (0.0079), spin 0.98 % (1.0 %). Tolerances ~1.5-2x.
    expectObliqueWithinTolerances(r);
}

TEST(ContactLaw, oblique_impact_of_equal_spheres_matches_walton_sliding_and_sticking_references)
{
    // Chung & Ooi's oblique impact of two identical spheres, same references with m_n = m/2.
    const bool csv = std::getenv("RFB_BENCHMARK_OUT") != nullptr;
    // |V| = 0.01 m/s: the spheres slide past each other by u0 t_c during the contact, which
    // turns the normal and feeds ~u0^2 t_c / (2a) into the normal speed; at 0.05 m/s that moved
    // the spin by 2 % at 87.5 deg.
    const SweepResult r = incidenceSweep(false, testAngles(csv), 0.01, "oblique_pair.csv");
    // Measured at dt/20 (test angles; full sweep in brackets): sliding |beta - Walton| 0.00047,
    // spin 0.21 %; sticking |beta - reference| 0.0045 (0.0068), |beta - closed form| 0.0035
    // (0.0061); all angles |beta - reference| 0.0081 (0.015, at 52.5 deg where beta drops
    // steeply), spin 1.2 % (1.2 %). Tolerances ~1.3-2x.
    expectObliqueWithinTolerances(r);
}
