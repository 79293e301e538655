"""What the docs' checks share: which files are the docs, and how the self-tests write crafted ones."""
import os
import stat


def docs_of(root):
    """README.md and docs/*.md under `root`, in that order (docs/ sorted), those that exist."""
    names = ["README.md"] + sorted("docs/" + n for n in os.listdir(os.path.join(root, "docs"))
                                   if n.endswith(".md"))
    return [n for n in names if os.path.isfile(os.path.join(root, n))]


def write(root, path, text, executable=False):
    """Writes `text` to `path` under `root`, making its folders; executable if asked."""
    path = os.path.join(root, path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    if executable:
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
