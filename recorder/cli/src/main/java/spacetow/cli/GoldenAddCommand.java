package spacetow.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.files.ExclusiveLock;
import spacetow.golden.GoldenBranch;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;
import spacetow.trace.Runs;
import spacetow.trace.diff.RunOutcome;

/** {@code spacetow golden add}: records a new golden as pending; accepting it adds it to the manifest. */
@Command(name = "add", mixinStandardHelpOptions = true,
        description = {"Record a new golden as pending.",
                "NAME is recorded from a level and an input script inside the repository; golden accept NAME",
                "stores it and adds its manifest entry, golden reject NAME drops it. With --branch-of PARENT --at N,",
                "NAME continues the golden PARENT from its update N with the script's inputs (a branch).",
                "Refused in CI. Exit 0 recorded, 2 on bad input."})
final class GoldenAddCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NAME", description = "The golden's name, e.g. level2-fuel (file golden/NAME.mcap).")
    String name;

    @Option(names = "--level", paramLabel = "N", description = "Level number, 1-based (not with --branch-of).")
    Integer level;

    @Option(names = "--branch-of", paramLabel = "PARENT", description = "A branch of the golden PARENT: its run"
            + " (level, configuration, seed) continued from update --at with the inputs of --input.")
    String branchOf;

    @Option(names = "--at", paramLabel = "N", description = "With --branch-of: the update of PARENT to continue from.")
    Long at;

    @Option(names = "--input", required = true, paramLabel = "FILE", description = "Input script inside the repository.")
    Path input;

    @Option(names = "--config", paramLabel = "KEY=VALUE", description = "World configuration override, as for record. Repeatable.")
    Map<String, String> config = new LinkedHashMap<>();

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "" + Runs.DEFAULT_SEED,
            description = "Debris seed. Default: ${DEFAULT-VALUE}, as every golden.")
    long seed;

    @Option(names = "--covers", paramLabel = "TEXT", description = "What the golden exercises, for a person.")
    String covers;

    @Mixin
    GoldenContext golden;

    @Override
    public Integer call() throws IOException {
        GoldenRepo repo = golden.writable("golden add");
        String script = script(repo);
        GoldenEntry entry;
        try {
            entry = branchOf == null ? fromStart(script) : branch(repo, script);
        } catch (IllegalArgumentException e) {
            throw new UserInputException("golden add " + name + ": " + e.getMessage(), e);
        }
        GoldenPending pending = repo.pending();
        // Under the lock on golden/ that update, accept, reject and review hold: never beside one of them.
        try (ExclusiveLock lock = GoldenUpdateCommand.lock(repo)) {
            pending.add(entry);
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        spec.commandLine().getOut().println("recorded " + entry.name() + " as a pending new golden "
                + repo.relative(pending.trace(entry.name())) + ": " + RunOutcome.of(pending.read(entry.name())).describe()
                + "\naccept with ./spacetow golden accept " + entry.name() + " (or golden review)");
        return ExitCode.OK;
    }

    private GoldenEntry fromStart(String script) {
        if (at != null) {
            throw new UserInputException("golden add " + name + ": --at needs --branch-of: the golden whose run"
                    + " continues from update " + at);
        }
        if (level == null) {
            throw new UserInputException("golden add " + name + ": needs --level N (or --branch-of PARENT --at N)");
        }
        // Stored in the current spelling, so the manifest does not carry the old one on.
        return new GoldenEntry(GoldenSelection.bare(name) + ".mcap", level, script,
                golden.oldSpellings().config("--config", config), seed,
                covers == null ? "level " + level + " from " + script : covers);
    }

    /** A branch of the golden --branch-of, on its level; level, configuration and seed are the parent's. */
    private GoldenEntry branch(GoldenRepo repo, String script) {
        if (at == null) {
            throw new UserInputException("golden add " + name + ": --branch-of needs --at N: the update of "
                    + branchOf + " to continue from");
        }
        if (level != null || !config.isEmpty() || spec.commandLine().getParseResult().hasMatchedOption("--seed")) {
            throw new UserInputException("golden add " + name + ": --branch-of " + branchOf + " runs with its"
                    + " parent's level, configuration and seed; leave out --level, --config and --seed");
        }
        String parentName = GoldenSelection.bare(branchOf);
        GoldenEntry parent = repo.manifest().entry(parentName);
        if (parent == null) {
            throw new UserInputException("golden add " + name + ": --branch-of " + branchOf
                    + ": no golden has that name; goldens: " + GoldenSelection.names(repo.manifest().entries()));
        }
        return GoldenEntry.branch(GoldenSelection.bare(name) + ".mcap", parent.level(), script,
                new GoldenBranch(parentName, at), covers == null ? parentName + " from update " + at + " with "
                        + script : covers);
    }

    /** The script as a path relative to the repository root, which the manifest stores. */
    private String script(GoldenRepo repo) {
        Path file = input.toAbsolutePath().normalize();
        Path base = repo.root().toAbsolutePath().normalize();
        if (!Files.isRegularFile(file)) {
            throw new UserInputException("--input " + input + ": no such file, expected an input script");
        }
        if (!file.startsWith(base)) {
            throw new UserInputException("--input " + input + ": must be inside the repository " + base
                    + " (the manifest names scripts relative to it)");
        }
        return base.relativize(file).toString().replace('\\', '/');
    }
}
