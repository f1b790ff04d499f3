# scenarios/mpl_two_dof.yaml (the two-degree-of-freedom guidance of Section 6.4 on the nominal
# entry) with the whole guidance on a LEON2 processor in the loop (thesis Section 6.5.2,
# docs/leon2.md): gnc launch starts qemu-system-sparc -M leon3_generic -cpu LEON2 with the guest
# image (scripts/build.sh --leon2) and the bridge node gnc-bridge in place of
# the trajectory-update and drag-tracking nodes. Every 10 s the guest runs the near-optimal
# feedback law Theta on the sensitivity catalog (the one mpl_two_dof uses: `auto`, prepared on
# first use and cached; bare metal gets it with the image through QEMU's loader, user mode over
# the link) and its drag tracker follows the newest accepted trajectory. Its terminal state
# agrees with mpl_two_dof to 1e-6 relative and it flies the same references.
# GNC_LEON2_LINK=user runs the same guest code under qemu-sparc over pipes instead.
name: mpl_leon2_two_dof
seed: 1

guidance:
  target: leon2-qemu   # trajectory update and drag tracker on the LEON2 guest
  leon2:
    on_guest_loss: end_run   # or keep_last_trajectory: track on with the last valid trajectory
  trajectory_update:
    mode: sensitivity
    period_s: 10         # 0.1 Hz (Section 6.5.1)
    latency_s: 0.1
    catalog: auto        # prepared on first use from this scenario's problem and cached
    fixed_reference: catalog
    asynchronous:
      enabled: false     # synchronous operation (the asynchronous trigger does not run on the guest)
  tracking:
    rate_hz: 10          # Section 6.5.1

output:
  dir: out/mpl_leon2_two_dof
