package spacetow.level;

/**
 * What a renderer draws behind a level: a vertical gradient between two colours ({@code #rrggbb})
 * and a star field of {@code stars} points placed by a generator seeded with {@code starSeed}, so
 * that every run draws the same sky without shipping image files.
 */
public record BackgroundDef(String top, String bottom, int stars, long starSeed) {
    public static final BackgroundDef DEFAULT = new BackgroundDef("#05060f", "#1a1030", 150, 1L);
}
