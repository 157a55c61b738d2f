plan: x
site: ÿşÃ( garbage €
