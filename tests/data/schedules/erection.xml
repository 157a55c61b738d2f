<?xml version="1.0" encoding="UTF-8"?>
<Project xmlns="http://schemas.microsoft.com/project">
  <Name>erection</Name>
  <Tasks>
    <Task><UID>0</UID><ID>0</ID><Name>erection</Name><OutlineLevel>0</OutlineLevel><Summary>1</Summary></Task>
    <Task><UID>1</UID><ID>1</ID><Name>Do G-1</Name><OutlineLevel>1</OutlineLevel><Duration>PT2H0M0S</Duration></Task>
    <Task><UID>2</UID><ID>2</ID><Name>Cure</Name><OutlineLevel>1</OutlineLevel><Duration>PT3H0M0S</Duration>
      <PredecessorLink><PredecessorUID>1</PredecessorUID><Type>1</Type><LinkLag>600</LinkLag><LagFormat>5</LagFormat></PredecessorLink></Task>
    <Task><UID>3</UID><ID>3</ID><Name>Do G-2</Name><OutlineLevel>1</OutlineLevel><Duration>PT1H30M0S</Duration>
      <PredecessorLink><PredecessorUID>2</PredecessorUID><Type>1</Type><LinkLag>0</LinkLag></PredecessorLink></Task>
  </Tasks>
</Project>
