"""One Processing algorithm per module; the provider discovers them."""
