"""The stable communication step of the shaft coupling (loadMode 1), from the
exact one-step map of the coupled linear two-mass model (dynamics/flange.rs,
"Communication step"; docs/drivetrain.md).

Model: both pairs turn as rigid bodies at the shaft mode's frequencies. J_a
is the FMU's pair at its gear (J2 + J1 (z2/z1)^2), J_b the far end (the next
stage's pair at its pinion). A Jacobi exchange at every communication point
t_c, as libcosim and a plain fmpy loop do it: the FMU integrates its gear
against the flange angle phi_b(t_c) + w_b(t_c) (t - t_c) and the held
flange speed (F2), the far end integrates against the held shaft torque
T(t_c); with --derivatives both use first-order extrapolations (the far
end's acceleration and the torque's rate at t_c). The step is stable when
the spectral radius of the map, without its rigid-body eigenvalue 1, is at
most 1 (+1e-6 for round-off).

Prints the two-stage example's largest stable step (without and with
derivatives), the small-damping law h_s = (2 c_s / k_s)(1 + J_b / J_a) and
the table of h_max / (2 c_s / k_s) over J_b / J_a and the shaft damping
ratio zeta_a = c_s / (2 sqrt(k_s J_a)).

usage: python scripts/coupling_stability.py
"""

import math

import numpy as np

#: The two-stage example (examples/two_stage_gearbox/OspSystemStructure.xml):
#: steel disks (7850 kg/m^3) from the 50 mm bore to the pitch circle m z,
#: 20 mm wide (the FMU's inertias when J1 = J2 = 0), m = 3 mm.
MODULE, FACE, BORE, RHO = 3e-3, 0.02, 0.05, 7850.0
SHAFT_STIFFNESS, SHAFT_DAMPING = 31808.62561759665, 1.26


def disk(z):
    d = MODULE * z
    return math.pi / 32 * RHO * FACE * (d ** 4 - BORE ** 4)


J_A = disk(50) + disk(25) * (50 / 25) ** 2
J_B = disk(30) + disk(60) * (30 / 60) ** 2


def expm(a):
    """exp(a) by scaling and squaring with a Taylor series (no scipy)."""
    n = max(0, int(math.ceil(math.log2(max(np.abs(a).sum(1).max(), 1e-300)))) + 1)
    s = a / 2 ** n
    e, t = np.eye(len(a)), np.eye(len(a))
    for k in range(1, 20):
        t = t @ s / k
        e = e + t
    for _ in range(n):
        e = e @ e
    return e


def radius(h, ja=J_A, jb=J_B, ks=SHAFT_STIFFNESS, cs=SHAFT_DAMPING, derivatives=False):
    """Spectral radius of the one-step map (the rigid-body eigenvalue 1 removed)."""
    d = 1.0 if derivatives else 0.0
    # The FMU: z = [phi_a, w_a, psi, w_f, a_f]: psi' = w_a - w_f, w_f' = a_f.
    ma = np.zeros((5, 5))
    ma[0, 1] = 1
    ma[1, 1], ma[1, 2], ma[1, 3] = -cs / ja, -ks / ja, cs / ja
    ma[2, 1], ma[2, 3] = 1, -1
    ma[3, 4] = d
    ea = expm(ma * h)
    # The far end: z = [phi_b, w_b, T, T'].
    mb = np.zeros((4, 4))
    mb[0, 1], mb[1, 2], mb[2, 3] = 1, 1 / jb, d
    eb = expm(mb * h)
    m = np.zeros((4, 4))
    for j in range(4):
        x = np.zeros(4)
        x[j] = 1
        phi_a, w_a, phi_b, w_b = x
        psi = phi_a - phi_b
        torque = ks * psi + cs * (w_a - w_b)
        acc_a, acc_b = -torque / ja, torque / jb
        rate = ks * (w_a - w_b) + cs * (acc_a - acc_b)
        za = ea @ np.array([phi_a, w_a, psi, w_b, acc_b])
        zb = eb @ np.array([phi_b, w_b, torque, rate])
        m[:, j] = [za[0], za[1], zb[0], zb[1]]
    ev = np.linalg.eigvals(m)
    rest = sorted(ev, key=lambda v: abs(v - 1))[2:]  # the double eigenvalue 1 of the rigid body
    return max(abs(v) for v in rest)


def largest_stable_step(**kw):
    hs = np.geomspace(1e-7, 1e-2, 500)
    r = [radius(h, **kw) for h in hs]
    k = next((i for i, x in enumerate(r) if x > 1 + 1e-6), None)
    if k is None or k == 0:
        return None
    a, b = hs[k - 1], hs[k]
    for _ in range(60):
        c = 0.5 * (a + b)
        if radius(c, **kw) > 1 + 1e-6:
            b = c
        else:
            a = c
    return a


def main():
    law = 2 * SHAFT_DAMPING / SHAFT_STIFFNESS
    zeta = SHAFT_DAMPING / (2 * math.sqrt(SHAFT_STIFFNESS * J_A))
    print(f"two-stage example: J_a = {J_A:.4e} kg m^2, J_b = {J_B:.4e} kg m^2 (J_b/J_a = {J_B / J_A:.3f}), "
          f"zeta_a = {zeta:.4f}")
    print(f"  2 c_s/k_s = {law:.4e} s (stableCommunicationStep); (F3) (2 c_s/k_s)(1 + J_b/J_a) = "
          f"{law * (1 + J_B / J_A):.4e} s")
    print(f"  largest stable step: held inputs {largest_stable_step():.4e} s, "
          f"first-order derivatives {largest_stable_step(derivatives=True):.4e} s")
    print("  without shaft damping: held inputs unstable at every step "
          f"(radius {radius(1e-5, cs=0.0) - 1:.2e} above 1 at 1e-5 s)")
    ratios = [1e-3, 1e-2, 0.1, 0.5, 1, 2, 10, 100]
    print("h_max / (2 c_s / k_s) for J_b/J_a = " + ", ".join(f"{r:g}" for r in ratios))
    for za in [0.005, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5]:
        cs = za * 2 * math.sqrt(SHAFT_STIFFNESS * J_A)
        row = [largest_stable_step(jb=J_A * r, cs=cs) / (2 * cs / SHAFT_STIFFNESS) for r in ratios]
        print(f"  zeta_a = {za:<5}: " + " ".join(f"{x:7.3f}" for x in row))


if __name__ == "__main__":
    main()
