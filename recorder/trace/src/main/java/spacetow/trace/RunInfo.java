package spacetow.trace;

import crappy.world.WorldConfig;

/**
 * Everything a replay rebuilds a run from, as the run metadata and the {@code /scene} message
 * carry it: the kind of run, the level or scene file (its name and whole text, so a trace stays
 * replayable after the shipped levels change), the world configuration the updates ran with, the
 * seed, and where the input came from.
 *
 * @param kind "game" (a SpaceTow level) or "scene" (a plain engine scene)
 * @param sourceFile the level or scene file's name, e.g. "level1.json"
 * @param sourceText the file's text, byte for byte as read
 * @param inputSource the input script's name ("none" for scenes)
 * @param inputSha256 SHA-256 of the input script's text ("" for scenes)
 * @param parent the trace this run continues from one of its updates, or null for a run from the start
 */
public record RunInfo(String kind, String sourceFile, String sourceText, WorldConfig config, long seed,
        String inputSource, String inputSha256, Parent parent) {
    public RunInfo {
        if (!kind.equals("game") && !kind.equals("scene")) {
            throw new IllegalArgumentException("run kind must be 'game' or 'scene' but was '" + kind + "'");
        }
    }

    /** A run from the start. */
    public RunInfo(String kind, String sourceFile, String sourceText, WorldConfig config, long seed,
            String inputSource, String inputSha256) {
        this(kind, sourceFile, sourceText, config, seed, inputSource, inputSha256, null);
    }

    /** This run continued from {@code parent} with the inputs of {@code inputSource}. */
    public RunInfo branchedFrom(Parent from, String source, String sha256) {
        return new RunInfo(kind, sourceFile, sourceText, config, seed, source, sha256, from);
    }

    /**
     * Whether {@code other} is the same run: equal but for the file its parent was read from
     * ({@link Parent#start()}), so a branch stays the same run when its parent is re-encoded.
     */
    public boolean sameRunAs(RunInfo other) {
        return startOnly().equals(other.startOnly());
    }

    private RunInfo startOnly() {
        return parent == null ? this : new RunInfo(kind, sourceFile, sourceText, config, seed, inputSource, inputSha256,
                parent.start());
    }

    /** The level or scene id: the file name without directories and ".json". */
    public String sourceId() {
        String name = sourceFile.substring(sourceFile.lastIndexOf('/') + 1);
        return name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
    }

    public String sourceSha256() {
        return Sha256.hex(sourceText);
    }
}
