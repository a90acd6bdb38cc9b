package spacetow.cli;

import java.nio.file.Path;
import java.util.Map;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.golden.Ci;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenUpdater;

/**
 * What every golden command is run against: the repository ({@code --root}) and whether it runs
 * in CI ({@code --ci} / {@code --no-ci}). CI is on when the {@code CI} environment variable is set
 * to anything except empty, {@code 0} or {@code false}, unless one of these says otherwise; in CI
 * nothing is written to golden/.
 */
final class GoldenContext {
    @Spec(Spec.Target.MIXEE)
    CommandSpec spec;

    @Option(names = "--root", paramLabel = "DIR", description = "Repository root. Default: the launcher's checkout, or the"
            + " nearest directory above the working directory with golden/manifest.json.")
    Path root;

    @Option(names = "--ci", negatable = true, description = {"Run as in CI (--ci) or not (--no-ci): in CI nothing is"
            + " written to golden/ and pending goldens fail. Default: on when CI is set and not empty, 0 or false."})
    Boolean ci;

    /** The process environment; tests replace it. */
    Map<String, String> environment = System.getenv();

    private OldSpellingNotices oldSpellings;

    /**
     * The repository at {@code --root}, or the one around the working directory; problems are bad
     * input. A manifest entry whose configuration spells a value the old way gets its notice.
     */
    GoldenRepo repo() {
        GoldenRepo repo;
        try {
            repo = root != null ? GoldenRepo.at(root) : GoldenRepo.locate(Path.of(""));
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        String manifest = repo.relative(repo.goldenDir().resolve("manifest.json"));
        for (GoldenEntry entry : repo.manifest().entries()) {
            oldSpellings().config(manifest + " (" + entry.name() + ")", entry.config());
        }
        return repo;
    }

    /** The notices of this run's old spellings (each printed once). */
    OldSpellingNotices oldSpellings() {
        if (oldSpellings == null) {
            oldSpellings = new OldSpellingNotices(spec);
        }
        return oldSpellings;
    }

    boolean ciOn() {
        return Ci.on(ci, environment);
    }

    /** Refuses a command that would write to golden/ in CI, as bad input; else the repository. */
    GoldenRepo writable(String what) {
        try {
            GoldenUpdater.refuseUnderCi(ci, environment, what);
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        }
        return repo();
    }
}
