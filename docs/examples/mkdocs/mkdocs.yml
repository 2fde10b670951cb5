# An MkDocs course site with Spline Lab: one module script for every page, then <spline-lab> in
# any Markdown page (Markdown keeps raw HTML as it is). `mkdocs serve` in this folder shows it.
#
# The element is loaded from a copy of the npm package in docs/spline-lab/ (what works today):
#   npm run build:package   (in a clone of Spline Lab), then copy dist-package/ to docs/spline-lab/
# or, in a project that installed the tarball, copy node_modules/spline-lab/ there. Once the
# package is published, the CDN's path can replace the copy:
#   - path: https://cdn.jsdelivr.net/npm/spline-lab@0.1.0/spline-lab.js
#
# Material's instant navigation replaces the page's content as the student moves between pages;
# each element keeps the student's edits per page and element (in session storage), so that
# coming back shows them again (tests/browser/mkdocs.test.ts).
site_name: Cubic splines
theme:
  name: material
  # The system's fonts: no request to Google Fonts (and the site works offline).
  font: false
  features:
    - navigation.instant
nav:
  - The natural spline: index.md
  - The cardinal spline: cardinal.md
# The package's own documents are not pages of the course.
exclude_docs: |
  spline-lab/*.md
extra_javascript:
  - path: spline-lab/spline-lab.js
    type: module
