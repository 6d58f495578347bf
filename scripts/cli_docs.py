#!/usr/bin/env python3
"""Writes the kyvadlo(1) man page and the bash completion from the built executable's own
--help, so both always list exactly the commands and options the program has.

Usage: cli_docs.py KYVADLO VERSION MAN_PAGE COMPLETION
"""
import re
import subprocess
import sys


def help_of(exe, words):
    out = subprocess.run([exe, *words, "--help"], check=True, capture_output=True, text=True).stdout
    # CLI11 prints argv[0] in the usage line; the page names the command as the user types it.
    return out.replace(exe, "kyvadlo")


def parse(text):
    """The summary, the usage line and the entries of each section (name, description)."""
    lines = text.splitlines()
    summary = lines[0].strip() if lines else ""
    usage = next((l[len("Usage: "):] for l in lines if l.startswith("Usage: ")), "kyvadlo")
    sections, current = {}, None
    for line in lines:
        header = re.fullmatch(r"(Options|Positionals|Subcommands):", line)
        if header:
            current = sections.setdefault(header.group(1), [])
        elif current is None or not line.strip():
            continue
        elif re.match(r"  \S", line):
            # "  NAME TYPE=default    description"; a long name puts its description below.
            m = re.match(r"  (\S.*?)(?:\s{2,}(\S.*))?$", line)
            current.append([m.group(1).strip(), (m.group(2) or "").strip()])
        elif current:
            current[-1][1] = (current[-1][1] + " " + line.strip()).strip()
    return summary, usage, sections


def roff(s):
    s = s.replace("\\", "\\e").replace("-", "\\-")
    return "\\&" + s if s[:1] in (".", "'") else s


def option_names(entries):
    names = []
    for name, _ in entries:
        flags = name.split()[0]
        names += [f for f in flags.split(",") if f.startswith("-")]
    return names


def main():
    exe, version, man_path, completion_path = sys.argv[1:5]
    summary, _, top = parse(help_of(exe, []))
    summary = re.sub(r"^kyvadlo:\s*", "", summary)
    commands = []  # (words, summary, usage, sections)
    pending = [[name.split()[0]] for name, _ in top.get("Subcommands", [])]
    while pending:
        words = pending.pop(0)
        s, usage, sections = parse(help_of(exe, words))
        commands.append((words, s, usage, sections))
        pending[0:0] = [words + [n.split()[0]] for n, _ in sections.get("Subcommands", [])]

    page = [
        f'.TH KYVADLO 1 "" "kyvadlo {version}" "User Commands"',
        ".SH NAME",
        "kyvadlo \\- " + roff(summary),
        ".SH SYNOPSIS",
        ".B kyvadlo",
        ".I command",
        "[\\fIoptions\\fR]",
        ".SH DESCRIPTION",
        "kyvadlo computes the motion of pendulums (closed forms where they exist, adaptive "
        "integrators elsewhere) and renders scene files (TOML) into figures (SVG, PDF, PNG, PS, "
        "EPS) and animations (MP4, WebM). Each command is described below; "
        "\\fBkyvadlo\\fR \\fIcommand\\fR \\fB\\-\\-help\\fR prints the same text.",
        ".SH COMMANDS",
    ]
    for words, s, usage, sections in commands:
        page += [".SS " + roff("kyvadlo " + " ".join(words)), roff(s), ".PP", ".B Usage:", roff(usage)]
        for title in ("Positionals", "Options", "Subcommands"):
            entries = [e for e in sections.get(title, []) if not e[0].startswith("-h,--help")]
            if not entries:
                continue
            page += [".PP", f".I {title}:"]
            for name, desc in entries:
                page += [".TP", "\\fB" + roff(name) + "\\fR", roff(desc)]
    page += [
        ".SH ENVIRONMENT",
        ".TP", ".B KYVADLO_DATA",
        "The folder holding \\fIstyles/\\fR and \\fIscenes/\\fR (the ready galleries). Without it, "
        "an installed kyvadlo uses \\fIPREFIX/share/kyvadlo\\fR beside its \\fIPREFIX/bin\\fR.",
        ".TP", ".B FONTCONFIG_FILE",
        "\\fIPREFIX/share/kyvadlo/fonts.conf\\fR pins the fonts to DejaVu and Computer Modern "
        "Unicode, as reference images for \\fBkyvadlo compare\\fR need.",
        ".SH EXIT STATUS",
        "0: success (for \\fBcompare\\fR: within tolerance); 1: a computation failed "
        "(for \\fBcompare\\fR: the images differ); 2: the request was wrong (a bad option or scene "
        "file; the message says where and what is allowed).",
        ".SH FILES",
        ".TP", ".I PREFIX/share/kyvadlo/styles/", "The styles a scene names (\\fBstyle = \"thesis\"\\fR).",
        ".TP", ".I PREFIX/share/kyvadlo/scenes/", "The ready galleries of \\fBkyvadlo gallery\\fR.",
        ".TP", ".I PREFIX/lib/cmake/kyvadlo/",
        "The CMake package: \\fBfind_package(kyvadlo)\\fR gives \\fBkyvadlo::kyvadlo\\fR and "
        "\\fBkyvadlo_add_figure_test()\\fR.",
    ]
    with open(man_path, "w") as f:
        f.write("\n".join(page) + "\n")

    cases = []
    for words, _, _, sections in commands:
        opts = option_names(sections.get("Options", [])) + [n.split()[0] for n, _ in sections.get("Subcommands", [])]
        cases.append(f'        "{" ".join(words)}") opts="{" ".join(opts)}" ;;')
    top_words = " ".join(n.split()[0] for n, _ in top.get("Subcommands", []))
    with open(completion_path, "w") as f:
        f.write(f"""# bash completion for kyvadlo {version}; generated from its --help.
_kyvadlo() {{
    local cur=${{COMP_WORDS[COMP_CWORD]}} prev=${{COMP_WORDS[COMP_CWORD-1]}} cmd="" opts="" i
    # The command: the words before the current one that are not options (bench takes two).
    for ((i = 1; i < COMP_CWORD; i++)); do
        case ${{COMP_WORDS[i]}} in -*) break ;; esac
        cmd="${{cmd:+$cmd }}${{COMP_WORDS[i]}}"
        [ "$cmd" = bench ] || break
    done
    if [ -z "$cmd" ]; then
        COMPREPLY=($(compgen -W "{top_words} --help" -- "$cur"))
        return
    fi
    case $cmd in
{chr(10).join(cases)}
    esac
    case $prev in
        --style) COMPREPLY=($(compgen -W "$(kyvadlo list 2>/dev/null | sed -n 's/^styles: //p' | tr -d ,)" -- "$cur")); return ;;
        --lang) COMPREPLY=($(compgen -W "cs en" -- "$cur")); return ;;
        --quality) COMPREPLY=($(compgen -W "draft final" -- "$cur")); return ;;
    esac
    if [ "$cmd" = gallery ] && [[ $cur != -* ]]; then
        COMPREPLY=($(compgen -W "$(kyvadlo list 2>/dev/null | sed -n 's/^gallery \\(.*\\):$/\\1/p')" -- "$cur"))
    elif [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    else
        COMPREPLY=($(compgen -f -- "$cur"))
    fi
}}
complete -o filenames -F _kyvadlo kyvadlo
""")


if __name__ == "__main__":
    main()
