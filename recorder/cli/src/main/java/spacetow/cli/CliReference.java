package spacetow.cli;

import picocli.CommandLine;

/**
 * The command reference of docs/cli.md, generated from the command tree: every command's help as
 * the command prints it, in tree order. CliReferenceTest fails when the document is stale.
 */
final class CliReference {
    /** Where the generated part of docs/cli.md starts; everything after it is this class's output. */
    static final String MARKER = "<!-- Generated from the command tree by CliReferenceTest: do not edit below this line. -->";
    /** Help is laid out at this width for the document, whatever the terminal. */
    private static final int WIDTH = 100;

    private CliReference() {
    }

    static String markdown() {
        StringBuilder sb = new StringBuilder();
        Main.everyCommand(Main.newCommandLine(), line -> section(sb, line));
        return sb.toString();
    }

    private static void section(StringBuilder sb, CommandLine line) {
        line.setUsageHelpWidth(WIDTH);
        line.setUsageHelpAutoWidth(false);
        String name = line.getCommandSpec().qualifiedName();
        sb.append("\n### ").append(name).append("\n\n```text\n");
        sb.append(line.getUsageMessage(CommandLine.Help.Ansi.OFF).stripTrailing()).append("\n```\n");
    }
}
