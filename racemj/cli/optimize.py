"""``racemj optimize``: multi-objective design of the airframe over the frame family, every candidate flown."""

from __future__ import annotations



def cmd_optimize(args) -> int:
    from ..backends import BackendOptions
    from ..io import begin_run
    from ..optimize.problem import load_problem
    from ..optimize.report import write_outputs
    from ..optimize.run import run_optimization

    problem = load_problem(args.problem)
    BackendOptions(args.backend)  # Ray missing is said before the folder is touched
    # the folder holds this run's outputs alone; candidates/ is the resumable store, kept
    begin_run(args.out, "--out", keep=("candidates",))
    if not args.quiet:
        from .progress import compile_notice

        compile_notice()
    import os

    jobs = args.jobs or os.cpu_count() or 1
    res = run_optimization(problem, args.out, seed=args.seed, jobs=jobs, backend=args.backend, address=args.address,
                           pop=args.pop, gen=args.gen, seeds=not args.no_seeds, progress=not args.quiet)
    summary = write_outputs(res, str(args.out))
    tot = summary["cost_per_candidate_s"].get("total")
    print(f"{summary['evaluated']} candidates ({summary['feasible']} feasible; {res.computed} computed, "
          f"{res.cached} from the store) in {res.wall_s:.0f} s"
          + (f"; {tot['median']:.2f} s median per flown candidate" if tot else ""))
    print(f"front: {len(res.front)} designs → {args.out}/front.md, {args.out}/front/*.yaml; knee {summary['knee']}, "
          f"utopia pick {summary['utopia_pick']}, best seed {summary['best_seed']}")
    print(f"report: {args.out}/report.md")
    return 0


def register(sub) -> None:
    from .common import add_quiet, bounded, bounds_text

    p = sub.add_parser("optimize", help="multi-objective airframe design (NSGA-II), every candidate built and flown",
                       description="Optimise the airframe (shape, wheelbases, arm angles and size, propeller, motor KV, "
                                   "battery) for the objectives of a problem file with pymoo NSGA-II. Every candidate "
                                   "is built, gets its own (fast) gains and is flown on the problem's tracks; results "
                                   "are cached per candidate in OUT/candidates, so an interrupted run resumes and the "
                                   "same seed gives the same front. Writes OUT/front.{md,csv}, OUT/front/*.yaml, "
                                   "OUT/figures/*.png and OUT/report.md.")
    p.add_argument("--problem", default="default", metavar="FILE",
                   help="'default' (racemj/optimize/default_problem.yaml; the default) or a problem YAML file")
    p.add_argument("--seed", type=bounded("optimize --seed"), default=0, metavar="N",
                   help=f"random seed of the optimiser, {bounds_text('optimize --seed')} (default 0)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (and result store)")
    p.add_argument("-j", "--jobs", type=bounded("--jobs"), default=None, metavar="N",
                   help=f"parallel evaluations, {bounds_text('--jobs')} (default: all cores; 1 = in this process)")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local process pool (default), or Ray tasks (pip install 'racemj[cluster]')")
    p.add_argument("--address", default=None, metavar="ADDR",
                   help="Ray cluster address for --backend ray (default: $RAY_ADDRESS, else a local Ray)")
    p.add_argument("--pop", type=bounded("optimize --pop"), default=None, metavar="N",
                   help=f"population size, {bounds_text('optimize --pop')} (default: the problem's)")
    p.add_argument("--gen", type=bounded("optimize --gen"), default=None, metavar="N",
                   help=f"generations, {bounds_text('optimize --gen')} (default: the problem's)")
    p.add_argument("--no-seeds", action="store_true", help="do not evaluate the 15 seed frames for the report")
    add_quiet(p)
    p.set_defaults(func=cmd_optimize)
