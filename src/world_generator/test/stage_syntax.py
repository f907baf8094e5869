"""A minimal reader of Stage world-file syntax for the tests: comments, words, quoted strings,
numbers, ( ) blocks and [ ] tuples. Enough to check what the writer emits is well formed."""
import re

# Stage allows indexed property names such as point[3]; they are one token.
TOKEN = re.compile(r'\s*(?:(#[^\n]*)|("[^"]*")|([A-Za-z_][\w.]*\[\d+\])|([()\[\]])|([^\s()\[\]"#]+))')


def tokenize(text):
    pos, out = 0, []
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m or m.end() == pos:
            if text[pos:].strip() == "":
                break
            raise SyntaxError("bad token at %d: %r" % (pos, text[pos:pos + 20]))
        pos = m.end()
        if m.group(1):
            continue
        out.append(m.group(2) or m.group(3) or m.group(4) or m.group(5))
    return out


def _value(tokens, i):
    t = tokens[i]
    if t == "[":
        vals, i = [], i + 1
        while tokens[i] != "]":
            vals.append(_atom(tokens[i]))
            i += 1
        return vals, i + 1
    return _atom(t), i + 1


def _atom(t):
    if t.startswith('"'):
        return t[1:-1]
    try:
        return float(t)
    except ValueError:
        return t


def parse_block(tokens, i=0, closing=None):
    """Returns (entries, i): entries is a list of (key, value) where value is an atom, a list
    or ('block', type, entries)."""
    entries = []
    while i < len(tokens):
        t = tokens[i]
        if t == ")":
            if closing != ")":
                raise SyntaxError("unbalanced )")
            return entries, i + 1
        if t in "([]":
            raise SyntaxError("unexpected %r" % t)
        if t == "define":
            name, parent = tokens[i + 1], tokens[i + 2]
            if tokens[i + 3] != "(":
                raise SyntaxError("define %s without a body" % name)
            body, i = parse_block(tokens, i + 4, ")")
            entries.append(("define", (name, parent, body)))
            continue
        if i + 1 < len(tokens) and tokens[i + 1] == "(":
            body, i = parse_block(tokens, i + 2, ")")
            entries.append((t, ("block", t, body)))
            continue
        value, i = _value(tokens, i + 1)
        entries.append((t, value))
    if closing:
        raise SyntaxError("missing )")
    return entries, i


def parse(text):
    return parse_block(tokenize(text))[0]


def get(entries, key, default=None):
    for k, v in entries:
        if k == key:
            return v
    return default
