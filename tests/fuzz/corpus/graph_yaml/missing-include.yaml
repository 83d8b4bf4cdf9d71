# expect: 2:10 included file 'base-does-not-exist.yaml' not found
include: base-does-not-exist.yaml
graph: missing_include
