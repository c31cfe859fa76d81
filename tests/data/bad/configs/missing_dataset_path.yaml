# expect: no such dataset directory
# names: /nonexistent/ilpo-dataset
demos:
  path: /nonexistent/ilpo-dataset
