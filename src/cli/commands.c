/* commands.c — the table of prv's commands and their help (commands.h).
 * Adding a command is adding its row here. */
#include "cli/commands.h"

#include <ctype.h>
#include <stdarg.h>
#include <string.h>

#include "figdiff/figdiff.h"

static const char run_help[] =
    "Runs the case file CASE: a transient (the step, ramp or flow table of its\n"
    "[input]), a static pressure-flow curve (run = static), or a sweep (a key\n"
    "given several values, e.g. h = 0.04 mm, 0.05 mm). Reads CASE and the valve\n"
    "file its [case] valve key names (relative to CASE). NAME is CASE's file\n"
    "name without .ini, or --name's. Writes, each file whole or not at all:\n"
    "  DIR/NAME.csv           the run every dt_out: time [s], pressures [bar],\n"
    "                         openings [mm], velocities [m/s], flows [L/min]\n"
    "                         (a static case: the pressure-flow curve)\n"
    "  DIR/NAME.metrics.json  the step-response measures (null where a measure\n"
    "                         does not exist), CVODE's statistics, and what\n"
    "                         produced them: version, commit, libraries, the\n"
    "                         files read with their SHA-256, the --set\n"
    "                         overrides and every parameter with where it was set\n"
    "  DIR/NAME.metrics.csv   a sweep's table: swept value against the measures;\n"
    "                         each member has its own NAME-MEMBER.csv and .json\n"
    "\n"
    "Options:\n"
    "  -o, --out DIR        the results folder (default: out)\n"
    "      --name NAME      name the outputs NAME, e.g. a run with overrides\n"
    "                       beside the base run (letters, digits, . _ + -)\n"
    "      --figures DIR    also the case's figures, NAME-KIND.png, .svg and\n"
    "                       .csv (the data plotted), into DIR\n"
    "      --pdf            with --figures: a PDF of each figure as well\n"
    "      --dpi N          with --figures: the PNG resolution, 30 to 1200 dots\n"
    "                       per inch (default 150)\n"
    "      --set KEY=VALUE  override a parameter of the case or its valve file,\n"
    "                       with its unit: --set h=0.04mm --set V1=2L; may be\n"
    "                       repeated, applied last; 'prv params' lists the keys\n"
    "\n"
    "Exit status: 0 ok; 1 bad case, valve file or option (nothing is written);\n"
    "2 the solver failed; 4 an output could not be written.\n";

static const char params_help[] =
    "Prints the parameter table to standard output: every key of a case or\n"
    "valve file with its section, its default in the unit it is written in,\n"
    "its allowed range, its source and what it is. Sources: T1 the paper's\n"
    "Table 1, S the paper's text, A assumed, N a numerical setting of prvsim.\n"
    "Reads nothing.\n"
    "\n"
    "Exit status: 0 ok; 1 bad usage, or a write error on standard output.\n";

static const char datasheet_help[] =
    "Computes the datasheet of a valve at the settings of its [datasheet]\n"
    "section (without one: five settings up to 315 bar at 60 L/min), stated as\n"
    "set pressures at a reference flow or as pilot cracking pressures: the\n"
    "pressure-flow curves (pq), the cracking pressures, the minimum pressure\n"
    "with port X vented, the effect of tank back pressure (tank), the step\n"
    "response (step) and the stability margin (stability). FILE.ini is a valve\n"
    "file, or a case file (a file with a [case] section: its valve with the\n"
    "case's values). NAME is FILE's file name without .ini. Writes, all of\n"
    "them or none:\n"
    "  DIR/datasheet.pdf               the datasheet, A4 pages\n"
    "  DIR/datasheet-CHART.png, .svg, .csv  each chart and its data\n"
    "\n"
    "It prints the PDF's path.\n"
    "\n"
    "Options:\n"
    "  -o, --out DIR        the datasheet's folder (default: out/datasheet-NAME)\n"
    "      --figures DIR    also each chart as DIR/datasheet-NAME-CHART.png, .svg\n"
    "                       and .csv, the names the report and make check use\n"
    "      --set KEY=VALUE  override a parameter, with its unit, as for prv run;\n"
    "                       may be repeated, applied last\n"
    "\n"
    "Exit status: 0 ok; 1 bad valve or case file or option; 2 the solver\n"
    "failed; 4 an output could not be written.\n";

static const char calibrate_help[] =
    "Fits the assumed (A) parameters named in the calibration file FILE to the\n"
    "targets it states (the paper's numbers), with GSL's Nelder-Mead simplex\n"
    "started from the best of a Sobol set. FILE's [calibration] base names the\n"
    "case every run starts from, [parameters] the parameters with their bounds\n"
    "and start (d_b = 0.4 mm .. 2.5 mm @ 2 mm), [runs] the runs (the base case\n"
    "with KEY=VALUE overrides), [targets] what each run must show. Prints the\n"
    "progress and the calibrated values to standard output, and writes the\n"
    "record, the Markdown file [calibration] record names (relative to FILE),\n"
    "whole or not at all. The valve file is not changed: put the values printed\n"
    "into it yourself.\n"
    "\n"
    "Exit status: 0 ok; 1 bad calibration file or case; 2 the fit could not\n"
    "run, or a run fails with the calibrated values (nothing is written);\n"
    "4 the record could not be written.\n";

static const char figdiff_help[] =
    "Compares figures with their references: REF and NEW are two PNG files, two\n"
    "CSV files or two folders (every *.png and *.csv compared, every *.svg\n"
    "checked for presence; a file in only one folder fails). A PNG passes when\n"
    "its pixels are identical or the RMS difference is at most --rms; a CSV\n"
    "when headers and rows match and every number is within\n"
    "atol(column) + rtol x |ref|. Prints one line per failing file.\n"
    "\n"
    "Options:\n"
    "      --diff-dir DIR   when something fails, write NAME-diff.png (changed\n"
    "                       pixels in red), the two images, and index.html\n"
    "                       showing reference, result and difference side by side\n"
    "      --rms TOL        PNG tolerance, RMS on the 0-255 scale (default 1)\n"
    "      --rtol R         CSV relative tolerance (default 0)\n"
    "      --atol [COLUMN=]A  CSV absolute tolerance in the column's unit, of the\n"
    "                       column COLUMN, of every column whose name ends in a\n"
    "                       unit ('[bar]=1e-3'), or of all columns (default 0);\n"
    "                       may be repeated\n"
    "      --               the arguments that follow are files\n"
    "\n"
    "Exit status: 0 everything matches; 1 bad usage or a missing REF or NEW;\n"
    "3 differences found; 4 a file could not be read or the difference files\n"
    "could not be written.\n";

static const char study_help[] =
    "Runs the study file FILE.ini: the case its [study] case key names (relative\n"
    "to FILE), once for every run of its design. [vary] gives the keys the\n"
    "design varies: a distribution (normal MEAN sd SD, truncated to the\n"
    "parameter's range; uniform LO HI) for monte-carlo, lhs and sobol designs, or\n"
    "values (range LO HI N, logrange LO HI N, or a list) for a grid; [grid] gives\n"
    "outer keys whose every combination is crossed with the design's runs;\n"
    "[spec] what a run must meet (overshoot_bar <= 3). The runs go to every core\n"
    "(threads), and across MPI ranks when mpirun or srun starts prv. NAME is\n"
    "FILE's file name without .ini. Writes, all of them or none (rank 0):\n"
    "  DIR/NAME.study.csv     one row per run in run order: run, each varied key\n"
    "                         with its unit, every measure (the metrics JSON's\n"
    "                         keys), status (ok or the run's error)\n"
    "  DIR/NAME.summary.json  per outer point: count, mean, sd, 5/50/95 %\n"
    "                         quantiles of every measure, and the yield of the\n"
    "                         [spec] with its 95 % Wilson interval\n"
    "  DIR/NAME.runs/         with traces = yes: each run's CSV, events, metrics\n"
    "The table's bytes do not depend on -j or on the number of ranks.\n"
    "\n"
    "Options:\n"
    "  -o, --out DIR        the results folder; required\n"
    "  -j N                 threads per process (default: one per core)\n"
    "      --figures DIR    also the study's figures into DIR: histograms and\n"
    "                       scatter plots (random designs) or the measures\n"
    "                       against the varied key (grids), PNG, SVG and CSV\n"
    "      --pdf            with --figures: a PDF of each figure as well\n"
    "      --dpi N          with --figures: the PNG resolution (default 150)\n"
    "      --set KEY=VALUE  override a parameter of the study's case, with its\n"
    "                       unit; may be repeated\n"
    "\n"
    "Exit status: 0 every run succeeded; 1 bad study file, case or option\n"
    "(nothing runs); 2 some runs failed (the table is complete and their\n"
    "status says why); 4 an output could not be written.\n";

static const char report_help[] =
    "Builds the report, one self-contained HTML file (figures embedded as SVG),\n"
    "from the Markdown file SOURCE.md and its prv directives (```prv figure,\n"
    "table, params, solver, claims, include, provenance). Reads SOURCE.md, the\n"
    "metrics NAME.metrics.json of every case it names, the figures NAME.svg, the\n"
    "files it includes, and every *.ini of the cases folder (provenance).\n"
    "Writes OUT.html whole or not at all.\n"
    "\n"
    "Options:\n"
    "      --data DIR       the metrics of the cases (prv run -o DIR); required\n"
    "      --figures DIR    the figures (prv run --figures DIR); required\n"
    "      --cases DIR      the case and valve files (default: cases)\n"
    "  -o, --out OUT.html   the report; required\n"
    "\n"
    "Environment: SOURCE_DATE_EPOCH, when set, is the date shown (seconds since\n"
    "1970); nothing else depends on the clock.\n"
    "\n"
    "Exit status: 0 ok; 1 bad usage, a bad source, or a case, figure or key it\n"
    "names that does not exist; 4 the report could not be written.\n";

const struct cli_command cli_commands[] = {
    {"run", cmd_run,
     "CASE [-o DIR] [--name NAME] [--figures DIR [--pdf] [--dpi N]] [--set KEY=VALUE]...",
     "run a case: results (CSV, JSON) and figures", run_help,
     "ini -o=dir --out=dir --name=word --figures=dir --pdf --dpi=number --set=param"},
    {"params", cmd_params, "", "print the parameter table: keys, units, defaults, sources",
     params_help, ""},
    {"datasheet", cmd_datasheet, "FILE.ini [--set KEY=VALUE]... [-o DIR] [--figures DIR]",
     "the datasheet of a valve: a PDF and its charts", datasheet_help,
     "ini -o=dir --out=dir --figures=dir --set=param"},
    {"calibrate", cmd_calibrate, "FILE", "fit the assumed parameters to the paper's numbers",
     calibrate_help, "ini"},
    {"figdiff", figdiff_main,
     "REF NEW [--diff-dir DIR] [--rms TOL] [--rtol R] [--atol [COLUMN=]A]...",
     "compare figures (PNG, CSV, folders) with their references", figdiff_help,
     "file --diff-dir=dir --rms=number --rtol=number --atol=number --"},
    {"study", cmd_study, "FILE.ini -o DIR [-j N] [--figures DIR [--pdf] [--dpi N]] [--set KEY=VALUE]...",
     "run a study: a design's runs of a case on every core and MPI rank", study_help,
     "ini -o=dir --out=dir -j=number --figures=dir --pdf --dpi=number --set=param"},
    {"report", cmd_report, "SOURCE.md --data DIR --figures DIR [--cases DIR] -o OUT.html",
     "build the report, one HTML file, from Markdown", report_help,
     "md --data=dir --figures=dir --cases=dir -o=file --out=file"},
};
const size_t cli_n_commands = sizeof cli_commands / sizeof cli_commands[0];

/* The exit codes as `prv --help` and the man page list them (exitcode.h). */
static const struct {
    int code;
    const char *meaning;
} exit_codes[] = {
    {PRV_EXIT_OK, "ok"},
    {PRV_EXIT_USAGE, "bad input or usage (nothing is written), or a write error on stdout"},
    {PRV_EXIT_SOLVER, "the solver failed: CVODE, a steady state or a fit did not converge"},
    {PRV_EXIT_DIFFERENT, "differences found (prv figdiff)"},
    {PRV_EXIT_IO, "I/O failure: an output could not be written"},
    {PRV_EXIT_INTERRUPTED, "interrupted (SIGINT, Ctrl-C); temporary files are removed"},
    {PRV_EXIT_TERMINATED, "stopped (SIGTERM); temporary files are removed"},
};

const struct cli_command *cli_find(const char *name)
{
    for (size_t i = 0; i < cli_n_commands; i++)
        if (!strcmp(cli_commands[i].name, name))
            return &cli_commands[i];
    return NULL;
}

void cli_print_usage(FILE *out)
{
    fputs("Usage: prv COMMAND [ARGUMENT]...\n"
          "  or:  prv help COMMAND\n"
          "  or:  prv --help | --version\n"
          "Simulates the dynamics of a compound (pilot-operated, two-stage) pressure\n"
          "relief valve: transients, static curves, sweeps, datasheets and a report,\n"
          "from case files. Values carry their units (bar, mm, L/min, ms).\n"
          "\n"
          "Commands:\n",
          out);
    for (size_t i = 0; i < cli_n_commands; i++)
        fprintf(out, "  %-10s %s\n", cli_commands[i].name, cli_commands[i].summary);
    fputs("\n'prv COMMAND --help' (or 'prv help COMMAND') tells what a command reads\n"
          "and writes and lists its options.\n"
          "\n"
          "Options:\n"
          "  -h, --help     print this help and exit\n"
          "      --version  print the version, the git commit it was built from and\n"
          "                 the versions of the libraries, and exit\n"
          "\n"
          "Exit status:\n",
          out);
    for (size_t i = 0; i < sizeof exit_codes / sizeof exit_codes[0]; i++)
        fprintf(out, "  %-4d %s\n", exit_codes[i].code, exit_codes[i].meaning);
}

/* "Usage: prv NAME SYNOPSIS": the first line of a command's help, and the line
 * after the message of a usage error. */
static void print_synopsis(const struct cli_command *c, FILE *out)
{
    fprintf(out, "Usage: prv %s%s%s\n", c->name, c->synopsis[0] ? " " : "", c->synopsis);
}

void cli_print_help(const struct cli_command *c, FILE *out)
{
    print_synopsis(c, out);
    fprintf(out, "%c%s.\n\n%s", toupper((unsigned char)c->summary[0]), c->summary + 1, c->help);
}

int cli_exit_status(enum transient_status st)
{
    switch (st) {
    case TRANSIENT_OK:
        return PRV_EXIT_OK;
    case TRANSIENT_SOLVER:
        return PRV_EXIT_SOLVER;
    case TRANSIENT_BAD_INPUT:
        break;
    }
    return PRV_EXIT_USAGE;
}

int cli_outsets_open(struct cli_outsets *o, const char *dir, const char *fig_dir, char *err,
                     size_t errlen)
{
    o->fig = NULL;
    if (outset_open(&o->data, dir, err, errlen) != 0)
        return PRV_EXIT_IO;
    if (fig_dir && outset_open(&o->figures, fig_dir, err, errlen) != 0) {
        outset_abort(&o->data);
        return PRV_EXIT_IO;
    }
    o->fig = fig_dir ? &o->figures : NULL;
    return PRV_EXIT_OK;
}

int cli_outsets_finish(struct cli_outsets *o, int rc, char *err, size_t errlen)
{
    struct outset *sets[2] = {&o->data, o->fig};
    size_t n = o->fig ? 2 : 1;
    o->fig = NULL;
    if (rc == 0)
        return outset_commit_all(sets, n, err, errlen) == 0 ? PRV_EXIT_OK : PRV_EXIT_IO;
    for (size_t i = 0; i < n; i++)
        outset_abort(sets[i]);
    return rc;
}

int cli_add_set(const char *name, const char *sets[], int *n, const char *word)
{
    if (*n == CLI_MAX_SETS)
        return cli_usage_error(name, "more than %d --set options", CLI_MAX_SETS), -1;
    sets[(*n)++] = word;
    return 0;
}

int cli_usage_error(const char *name, const char *fmt, ...)
{
    const struct cli_command *c = cli_find(name);
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "prv %s: ", name);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    if (c)
        print_synopsis(c, stderr);
    fprintf(stderr, "Try 'prv %s --help' for more information.\n", name);
    return PRV_EXIT_USAGE;
}
