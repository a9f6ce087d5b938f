set(X)
