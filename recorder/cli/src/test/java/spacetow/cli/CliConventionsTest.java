package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The conventions of docs/cli.md, checked on every command of the tree, so a new command cannot
 * drift from them: descriptions are whole sentences, every command has an example that parses,
 * the main output is -o/--out, replacing is -f/--force, and -V/--version answers everywhere.
 */
class CliConventionsTest {
    /** The commands that write files, each with the option naming its output. */
    private static final Set<String> WRITERS = Set.of("spacetow record", "spacetow sim", "spacetow diff",
            "spacetow render", "spacetow play", "spacetow mcap recover", "spacetow mcap conformance write",
            "spacetow bench accuracy", "spacetow bench frontier", "spacetow trace upgrade");

    private static List<CommandLine> commands() {
        List<CommandLine> all = new ArrayList<>();
        Main.everyCommand(Main.newCommandLine(), all::add);
        return all;
    }

    private static String text(String[] lines) {
        return String.join(" ", lines).strip();
    }

    private static boolean sentence(String s) {
        return !s.isEmpty() && (s.endsWith(".") || s.endsWith(")") || s.endsWith(".)") || s.endsWith(":"));
    }

    @Test
    void everyCommandAndOptionHasAWholeDescription() {
        List<String> bad = new ArrayList<>();
        for (CommandLine line : commands()) {
            CommandSpec spec = line.getCommandSpec();
            String[] description = spec.usageMessage().description();
            if (!sentence(text(description))) {
                bad.add(spec.qualifiedName() + ": '" + text(description) + "'");
            }
            // The first line is the summary in the parent's command list: a whole sentence too.
            if (description.length > 1 && !sentence(description[0].strip())) {
                bad.add(spec.qualifiedName() + " summary: '" + description[0] + "'");
            }
            for (OptionSpec option : spec.options()) {
                if (!option.hidden() && !sentence(text(option.description()))) {
                    bad.add(spec.qualifiedName() + " " + option.longestName() + ": '" + text(option.description()) + "'");
                }
            }
            spec.positionalParameters().stream().filter(p -> !p.hidden() && !sentence(text(p.description())))
                    .forEach(p -> bad.add(spec.qualifiedName() + " " + p.paramLabel() + ": '" + text(p.description()) + "'"));
        }
        assertEquals(List.of(), bad, "descriptions that are missing or cut short");
    }

    @Test
    void everyCommandHasAnExampleThatParses() {
        List<String> missing = new ArrayList<>();
        for (CommandLine line : commands()) {
            String name = line.getCommandSpec().qualifiedName();
            List<String> examples = CommandExamples.of(name);
            if (examples.isEmpty()) {
                missing.add(name);
            }
            assertTrue(line.getUsageMessage().contains("Example"), name + " help shows its example");
            for (String example : examples) {
                String args = example.startsWith("source <(") ? example.substring(9, example.length() - 1) : example;
                List<String> words = new ArrayList<>(Arrays.asList(args.split(" +")));
                assertEquals("spacetow", words.remove(0), example);
                CommandLine.ParseResult parsed = Main.newCommandLine().parseArgs(words.toArray(String[]::new));
                CommandLine.ParseResult leaf = parsed;
                while (leaf.hasSubcommand()) {
                    leaf = leaf.subcommand();
                }
                String parsedName = leaf.commandSpec().qualifiedName();
                assertTrue(parsedName.equals(name) || name.equals("spacetow") || example.startsWith(name + " "),
                        example + " runs " + parsedName);
            }
        }
        assertEquals(List.of(), missing, "commands without an example");
        List<String> names = commands().stream().map(c -> c.getCommandSpec().qualifiedName()).toList();
        assertTrue(names.containsAll(CommandExamples.all().keySet()), "examples of commands that do not exist");
    }

    @Test
    void theMainOutputIsDashODashDashOutAndReplacingIsDashFDashDashForce() {
        for (CommandLine line : commands()) {
            CommandSpec spec = line.getCommandSpec();
            String name = spec.qualifiedName();
            for (OptionSpec option : spec.options()) {
                List<String> names = List.of(option.names());
                if (option.hidden()) {
                    continue;
                }
                assertFalse(names.contains("--output"), name + ": --output is spelt -o/--out");
                if (names.contains("--out")) {
                    assertEquals(List.of("-o", "--out"), names, name + ": the main output is -o/--out");
                }
                if (names.contains("-o")) {
                    assertTrue(names.contains("--out"), name + ": -o is --out");
                }
                if (names.contains("-f") || names.contains("--force")) {
                    assertEquals(List.of("-f", "--force"), names, name);
                    assertTrue(WRITERS.contains(name), name + " has --force but writes nothing");
                }
            }
            if (WRITERS.contains(name)) {
                assertTrue(spec.optionsMap().containsKey("--force"), name + " writes, so it takes -f/--force");
            }
        }
    }

    @Test
    void versionAnswersOnEveryCommandWithTheProductCommitAndFormats() {
        CliRun root = CliRun.run("--version");
        assertEquals(ExitCode.OK, root.code());
        List<String> lines = root.out().lines().toList();
        assertTrue(lines.get(0).matches("spacetow \\S+ \\(commit \\S+\\)"), lines.get(0));
        assertTrue(lines.get(1).startsWith("trace format: writes 2 (1 with --format-version 1), reads 1 and 2"), lines.get(1));
        for (CommandLine line : commands()) {
            List<String> words = new ArrayList<>(Arrays.asList(line.getCommandSpec().qualifiedName().split(" ")));
            words.remove(0);
            words.add("-V");
            CliRun r = CliRun.run(words.toArray(String[]::new));
            assertEquals(ExitCode.OK, r.code(), words.toString());
            assertEquals(root.out(), r.out(), words + " prints the same version");
        }
    }
}
