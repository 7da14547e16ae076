# The documentation site: python scripts/docs.py build (strict, into site/) or serve.
site_name: hfv-ros
site_description: A ROS 2 Jazzy node graph flying the flexible hypersonic vehicle of Parker et al. (2007) under adaptive controllers
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false   # the built site opens from the file system too (site/index.html)

theme:
  name: material
  features:
    - navigation.tabs
    - navigation.sections
    - navigation.top
    - search.suggest
    - content.code.copy
  palette:
    - scheme: default
      primary: indigo
      toggle: {icon: material/brightness-7, name: Dark mode}
    - scheme: slate
      primary: indigo
      toggle: {icon: material/brightness-4, name: Light mode}

# a broken link, a missing page, an anchor that is not there, or a page left out of the nav:
# each is a warning, and strict mode fails the build on it (tests/test_docs.py)
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src/hfv_runtime, src/hfv_plant, src/hfv_control, src/hfv_sim, src/hfv_tools, src/hfv_campaign, src/hfv_bringup]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2
            show_signature_annotations: false
            show_if_no_docstring: false

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorials:
      - Your own law: tutorials/own-law.md
      - Your own controller node: tutorials/own-node.md
      - A campaign, locally and on a Dask cluster: tutorials/campaign.md
      - Faults, and what the graph does: tutorials/faults.md
      - Watching in Foxglove: foxglove/README.md
  - How it works:
      - Architecture: architecture.md
      - The graph, the loop and its timing: graph.md
      - Packages and layout: how-it-works/packages.md
      - Controllers: controllers.md
      - Sensors and measured rates: sensors.md
      - Bags: bags.md
      - The batched engine: batch.md
      - Campaigns: campaigns.md
      - Faults in depth: faults.md
  - Reference:
      - Topics and messages: reference/topics.md
      - Command lines: reference/cli.md
      - Scenario keys: reference/scenario.md
      - Campaign-spec keys: reference/campaign-spec.md
      - Python API:
          - hfv_runtime: reference/api/hfv_runtime.md
          - hfv_plant: reference/api/hfv_plant.md
          - hfv_control: reference/api/hfv_control.md
          - hfv_sim: reference/api/hfv_sim.md
          - hfv_tools: reference/api/hfv_tools.md
          - hfv_campaign: reference/api/hfv_campaign.md
          - hfv_bringup: reference/api/hfv_bringup.md
  - Results:
      - The verdict: verdict.md
      - The claims table: claims_table.md
      - "Scorecard: the example law pid": scorecard/scorecard.md
      - The reproduction, one scenario: results/reproduction.md
      - Earlier campaign readings: results/campaign-readings.md
      - Open questions: questions.md
      - Performance: results/performance.md
      - Measured by hand, earlier: results/performance-history.md
  - Development:
      - Tests, benchmarks, a new study: development.md
      - Changelog: changelog.md
