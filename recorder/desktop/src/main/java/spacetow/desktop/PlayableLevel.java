package spacetow.desktop;

import spacetow.level.LevelDef;

/**
 * One entry of the title screen's level select: a shipped level, or the level file given to
 * {@code play --level-file}. A level file keeps its best runs under {@code file:NAME} (NAME is
 * the file name without {@code .json}), so a file called {@code level1.json} never takes the
 * shipped level 1's best run.
 *
 * @param level the parsed level (title, start poses) drawn on the title screen
 * @param bestRunId the key of its best runs in {@code best-runs.json} (without the assist suffix)
 * @param label how reports name it: "level 2", or "level file cave.json"
 */
record PlayableLevel(LevelDef level, String bestRunId, String label) {
    static PlayableLevel shipped(int number, LevelDef level) {
        return new PlayableLevel(level, level.id(), "level " + number);
    }

    static PlayableLevel fromFile(String fileName, LevelDef level) {
        return new PlayableLevel(level, "file:" + level.id(), "level file " + fileName);
    }
}
