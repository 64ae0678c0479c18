# Overlay: write every figure as PDF (vector, Type-3 fonts) beside the PNG, e.g. for a publication:
#   snakemake --cores 2 --configfile config/pdf.yaml
figure_files:
  formats: [png, pdf]
