# helper of exp_knowledge_multi_document.yaml: a second document
facts:
  - extra(a)
---
facts:
  - extra(b)
