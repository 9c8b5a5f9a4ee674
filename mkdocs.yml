# The reference manual, built from docs/ by Debian's mkdocs (scripts/install_deps.sh):
#   mkdocs build --strict --site-dir build/docs_site   (the ctest docs_site runs it)
site_name: grasp
site_description: Grasp planning and evaluation by disturbance-force rejection
docs_dir: docs
theme:
  name: mkdocs
markdown_extensions:
  - tables
  - toc:
      permalink: false
nav:
  - Home: index.md
  - Conventions and frames: conventions.md
  - Commands:
      - The command line: commands/index.md
      - grasp eval: commands/eval.md
      - grasp plan: commands/plan.md
      - grasp db: commands/db.md
      - grasp report: commands/report.md
      - grasp bench: commands/bench.md
      - grasp gripper: commands/gripper.md
      - grasp validate: commands/validate.md
      - grasp scene: commands/scene.md
  - Grippers: grippers.md
  - Contact model: contact-model.md
  - Scaling out on a cluster: cluster.md
  - Formats:
      - Mesh files: formats/meshes.md
      - Contacts file: formats/contacts.md
      - Eval JSON: formats/eval-json.md
      - Plan JSON: formats/plan-json.md
      - Poses files: formats/poses.md
      - Scene files: formats/scene.md
      - Validate JSON: formats/validate-json.md
      - PLY files: formats/ply.md
      - CSV files: formats/csv.md
      - Bench outputs: formats/bench-output.md
      - Database schema: formats/database.md
      - ACRONYM export (HDF5): formats/acronym.md
  - Python: python.md
  - C++ API and CMake package: cpp.md
  - Simulation model: simulation-model.md
  - Limits on input: reliability.md
  - Layout and design: architecture.md
  - Tests: tests.md
  - Benchmarks: benchmarks.md
  - Data: data.md
