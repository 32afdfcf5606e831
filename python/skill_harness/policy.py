"""The protocol of a Python peg-ring policy (``skill_harness.run(..., policy=obj)``).

The harness keeps everything but the model: the behavior tree, the sensing and its thresholds, the step rules
of its BLS policy (a correction is clipped to ``policy.max_correction_m``, one that turns back against the
previous step to ``policy.reversal_step_ratio`` of it, and the next point stays in the search disk of
``policy.search_radius_m``), the relabelling of the paper's §III.B.4, the logs and the tables. The object sees
what a real robot has and nothing more: no ground truth reaches it.

Units and frames, the same as the C++ policies':

* a wrench is 6 numbers (f_x, f_y, f_z in N, then tau_x, tau_y, tau_z in N·m) in the F/T sensor's frame (the
  flange frame: the tool hangs along -z; a contact that pushes the tool up reads f_z > 0), as the cell
  measured it: filtered, tared, averaged over the settle window after the guard tripped;
* a correction is 2 numbers (x, y in metres, world frame): the move from the failed insertion point towards
  the hole.

Methods (NumPy float64 arrays in, anything array-like out):

``calibrate(wrenches, corrections)``
    Once per run, before the first insertion: the K calibration probes of the paper's initialization
    (``policy.calibration_directions`` of them, at ``policy.calibration_radius_m`` from the taught centre).
    ``wrenches`` is K x 6, ``corrections`` K x 2: the vector from each probe back to the centre (minus the
    probe's offset).
``predict(wrench) -> correction``
    After each failed attempt, once (the budget's last one too, though that move is not made): ``wrench``
    has shape (6,), return 2 numbers. The log keeps the move it caused (``next_point_m``), not the answer.
``update(wrenches, corrections)`` (optional)
    After each successful insertion with at least one failed attempt: the failed attempts relabelled as the
    paper does (each with the vector from its point to the successful point p*, or to the hole's centre the
    cell located with ``policy.relabel`` "located_centre"). Attempts the cell saw disturbed are left out.
``end_insertion(success, wrenches)`` (optional)
    After each insertion, before ``update``: whether the cell detected a success, and the wrench of every
    attempt of the insertion (n x 6, the last one the success's when it succeeded).
``begin_run(context)`` (optional)
    At the start of each run, before ``calibrate``: a :class:`skill_harness.PolicyContext` with the
    policy's ``seed`` (derived from the run's seed, as the C++ BLS's weights are), the run's ``run_seed``, the experiment's policy settings and ``map_inputs(wrench,
    map="")``, the input maps of the C++ policies (``raw``, ``tool_frame``, ``contact_polar``).
    :class:`skill_harness.BlsModel` ``(context, update="greville")`` is the C++ policy's BLS for the run.
``name`` (optional attribute)
    The group's name in the result tables (default: the class name).

Each run works on its own copy of the object (the run's child process is forked from the batch), so state
learned in one run never reaches another, and nothing a run learns comes back to the caller's object. An
exception raised by any method fails that run: its error in ``summary.json`` (``failed_runs``) carries the
method's name and the Python traceback; the other runs go on.
"""


class CppBls:
    """The C++ policy's BLS behind this protocol, learning by Greville's update as the ``bls`` policy does.

    A run with it gives the ``bls`` policy's attempts bit for bit (tested), so it is the baseline a Python
    policy is measured against, and a starting point to subclass (override ``predict`` to post-process the
    BLS's answer, say)."""

    name = "wrapped_bls"

    def begin_run(self, context):
        from ._core import BlsModel
        self.model = BlsModel(context, update="greville")

    def calibrate(self, wrenches, corrections):
        self.model.fit(wrenches, corrections)

    def predict(self, wrench):
        return self.model.predict(wrench)

    def update(self, wrenches, corrections):
        self.model.update(wrenches, corrections)
